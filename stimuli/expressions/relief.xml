<?xml version="1.0" encoding="UTF-8"?>
<!-- Relief: the release after a feared outcome does not happen (Ortony, Clore & Collins
     1988; Sweeny & Vohs 2012). Composite: brows slightly raised (AU1 C + AU2 B: the
     worry let go), relaxed lids (no droop: relief is not drowsiness), a soft smile
     (AU12 at 0.65) with a trace of cheek raise (AU6 A: light crow's feet, less than joy's and
     satisfaction's; its upper-lid share taken out again, so the lids stay open) and the lips slightly parted as in an exhalation (AU25 B, AU26 A).
     Scherer's appraisal of goal conduciveness after obstruction predicts the relaxation
     of the upper face. -->
<expression emotion="relief" version="1">
  <description>Release and an exhale: AU1 C + AU2 B + AU6 A + AU12 0.65 + AU25 B + AU26 A, upper lids kept open</description>
  <au id="1" intensity="C"/>   <!-- inner brow raiser -->
  <au id="2" intensity="B"/>   <!-- outer brow raiser -->
  <au id="6" intensity="A"/>   <!-- cheek raiser: a trace -->
  <au id="12" intensity="0.65"/>  <!-- lip corner puller: a soft smile -->
  <au id="25" intensity="B"/>  <!-- lips part -->
  <au id="26" intensity="A"/>  <!-- jaw drop -->
  <fap id="19" name="close_t_l_eyelid" value="-10.5"/>  <!-- AU6's upper-lid share taken out: -->
  <fap id="20" name="close_t_r_eyelid" value="-10.5"/>  <!-- open, relaxed lids, no droop -->
</expression>
