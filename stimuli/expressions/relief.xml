<?xml version="1.0" encoding="UTF-8"?>
<!-- Relief: the release after a feared outcome does not happen (Ortony, Clore & Collins
     1988; Sweeny & Vohs 2012). Composite: brows slightly raised (AU1 B + AU2 A), lids
     neutral (no droop: relief is not drowsiness), a soft smile (AU12 C, no cheek raise)
     and lips slightly parted and pushed forward as in an exhalation (AU25 B with a
     small lip funnel, AU26 A). Scherer's appraisal of goal conduciveness after
     obstruction predicts the relaxation of the upper face. -->
<expression emotion="relief" version="1">
  <description>Release and an exhale: AU1 B + AU2 A + AU12 C + AU25 B + AU26 A, lips pushed forward</description>
  <au id="1" intensity="B"/>   <!-- inner brow raiser -->
  <au id="2" intensity="A"/>   <!-- outer brow raiser -->
  <au id="12" intensity="C"/>  <!-- lip corner puller: a soft smile -->
  <au id="25" intensity="B"/>  <!-- lips part -->
  <au id="26" intensity="A"/>  <!-- jaw drop -->
  <fap id="16" name="push_b_lip" value="120"/>  <!-- lips pushed forward and rounded: the exhale -->
  <fap id="17" name="push_t_lip" value="140"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="-40"/>
  <fap id="54" name="stretch_r_cornerlip_o" value="-40"/>
</expression>
