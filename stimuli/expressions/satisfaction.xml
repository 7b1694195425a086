<?xml version="1.0" encoding="UTF-8"?>
<!-- Satisfaction: contentment with one's own or a desired outcome (OCC "satisfaction";
     Shiota, Keltner & John 2006 on contentment). Composite: a clearly visible
     closed-lip smile (AU12 D with the lips kept together by a light AU24 B) and a
     moderate cheek raise (AU6 C) that softens the lower lids: contented, not laughing. -->
<expression emotion="satisfaction" version="1">
  <description>Contented closed-lip smile: AU12 D + AU6 C + AU24 B</description>
  <au id="12" intensity="D"/>  <!-- lip corner puller -->
  <au id="6" intensity="C"/>   <!-- cheek raiser -->
  <au id="24" intensity="B"/>  <!-- lip presser: the lips stay closed -->
</expression>
