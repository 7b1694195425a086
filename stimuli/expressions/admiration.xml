<?xml version="1.0" encoding="UTF-8"?>
<!-- Admiration: approval of someone else's praiseworthy act (OCC), close to awe
     (Shiota, Keltner & Mossman 2007: AU1 + AU2 + AU5 with the jaw dropped, often with
     a slight smile). Composite: raised brows (AU1 D + AU2 D), widened eyes (AU5 B),
     a light smile (AU12 C) and lips slightly parted (AU25 B + AU26 A). -->
<expression emotion="admiration" version="1">
  <description>Awed, approving: AU1 D + AU2 D + AU5 B + AU12 C + AU25 B + AU26 A</description>
  <au id="1" intensity="D"/>   <!-- inner brow raiser -->
  <au id="2" intensity="D"/>   <!-- outer brow raiser -->
  <au id="5" intensity="B"/>   <!-- upper lid raiser -->
  <au id="12" intensity="C"/>  <!-- lip corner puller -->
  <au id="25" intensity="B"/>  <!-- lips part -->
  <au id="26" intensity="A"/>  <!-- jaw drop -->
</expression>
