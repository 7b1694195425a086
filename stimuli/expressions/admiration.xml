<?xml version="1.0" encoding="UTF-8"?>
<!-- Admiration: approval of someone else's praiseworthy act (OCC), close to awe
     (Shiota, Keltner & Mossman 2007: AU1 + AU2 + AU5, often with a slight smile, lips
     parted). Composite: raised brows (AU1 D + AU2 D), widened eyes (AU5 C), a light
     smile (AU12 C) and the lips parted (AU25 C) with only a trace of jaw drop (AU26 A),
     so it reads as impressed rather than surprised. -->
<expression emotion="admiration" version="1">
  <description>Impressed, approving: AU1 D + AU2 D + AU5 C + AU12 C + AU25 C + AU26 A</description>
  <au id="1" intensity="D"/>   <!-- inner brow raiser -->
  <au id="2" intensity="D"/>   <!-- outer brow raiser -->
  <au id="5" intensity="C"/>   <!-- upper lid raiser -->
  <au id="12" intensity="C"/>  <!-- lip corner puller -->
  <au id="25" intensity="C"/>  <!-- lips part -->
  <au id="26" intensity="A"/>  <!-- jaw drop: a trace -->
</expression>
