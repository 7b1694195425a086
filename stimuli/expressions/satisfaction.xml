<?xml version="1.0" encoding="UTF-8"?>
<!-- Satisfaction: contentment with one's own or a desired outcome (OCC "satisfaction";
     Shiota, Keltner & John 2006 on contentment). Composite: a clearly visible
     closed-lip smile (AU12 E with the lips kept together by AU24 B) and a cheek raise
     (AU6 D) that lifts the lower lids: a contented, closed-mouth Duchenne smile, not a
     laugh (joy shows the teeth). -->
<expression emotion="satisfaction" version="1">
  <description>Contented closed-lip smile: AU12 E + AU6 D + AU24 B</description>
  <au id="12" intensity="E"/>  <!-- lip corner puller -->
  <au id="6" intensity="D"/>   <!-- cheek raiser -->
  <au id="24" intensity="B"/>  <!-- lip presser: the lips stay closed -->
</expression>
