<?xml version="1.0" encoding="UTF-8"?>
<!-- Admiration: approval of someone else's praiseworthy act (OCC), close to awe
     (Shiota, Keltner & Mossman 2007: AU1 + AU2 + AU5, often with a slight smile, lips
     parted). Composite: the whole brow fully raised with forehead lines (AU1 D + AU2 E;
     AU1 at E would take the blends past what the inner brow skin can stretch),
     the eyes clearly widened, white showing above the iris (AU5 D), a light smile
     (AU12 C) and the lips parted (AU25 C) with the jaw a little dropped (AU26 B): impressed
     rather than surprised (surprise drops the jaw further and has no smile). -->
<expression emotion="admiration" version="1">
  <description>Impressed, approving: AU1 D + AU2 E + AU5 D + AU12 C + AU25 C + AU26 B</description>
  <au id="1" intensity="D"/>   <!-- inner brow raiser -->
  <au id="2" intensity="E"/>   <!-- outer brow raiser -->
  <au id="5" intensity="D"/>   <!-- upper lid raiser: white above the iris -->
  <au id="12" intensity="C"/>  <!-- lip corner puller -->
  <au id="25" intensity="C"/>  <!-- lips part -->
  <au id="26" intensity="B"/>  <!-- jaw drop: a little -->
</expression>
