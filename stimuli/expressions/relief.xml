<?xml version="1.0" encoding="UTF-8"?>
<!-- Relief: the release after a feared outcome does not happen (Ortony, Clore & Collins
     1988; Sweeny & Vohs 2012). Composite: the inner brows a little raised (AU1 C: the
     worry let go; the outer brows stay, unlike admiration), the lids open and relaxed
     (no lid raise, no cheek raise, no droop: relief is not drowsiness), a soft smile
     (AU12 C) and the jaw let down with the lips loosely parted and the corners a little
     in, a rounded opening as in an exhalation, the "phew" (AU25 B + AU26 C, FAPs 53/54).
     Scherer's appraisal of goal conduciveness after an obstruction predicts the
     relaxation of the face. -->
<expression emotion="relief" version="1">
  <description>Release and an exhale: AU1 C + AU12 C + AU25 B + AU26 C, corners a little in</description>
  <au id="1" intensity="C"/>   <!-- inner brow raiser -->
  <au id="12" intensity="C"/>  <!-- lip corner puller: a soft smile -->
  <au id="25" intensity="B"/>  <!-- lips part -->
  <au id="26" intensity="C"/>  <!-- jaw drop: the exhale -->
  <fap id="53" name="stretch_l_cornerlip_o" value="-90"/>  <!-- corners a little in: -->
  <fap id="54" name="stretch_r_cornerlip_o" value="-90"/>  <!-- a rounded opening -->
</expression>
