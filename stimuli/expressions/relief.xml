<?xml version="1.0" encoding="UTF-8"?>
<!-- Relief: the release after a feared outcome does not happen (Ortony, Clore & Collins
     1988; Sweeny & Vohs 2012). Composite: the face lets go. The inner brows only a little
     raised (AU1 B: the worry let go; admiration raises the whole brow), the upper lids
     relaxed and a little lowered (FAPs 19/20 +130 IRISD: the lid covers the top of the
     iris, not the pupil; not closed, not drowsy; admiration widens the eyes), a soft,
     relaxed smile (AU12 C, no stretch) and the lips parted softly, the jaw barely let
     down, as in an exhalation, the "phew" (AU25 B + AU26 A; admiration opens wider). Scherer's appraisal of goal
     conduciveness after an obstruction predicts the relaxation of the face. -->
<expression emotion="relief" version="1">
  <description>Release and an exhale, lids relaxed: AU1 B + AU12 C + AU25 B + AU26 A, upper lids a little lowered</description>
  <au id="1" intensity="B"/>   <!-- inner brow raiser: only a little -->
  <au id="12" intensity="C"/>  <!-- lip corner puller: a soft smile -->
  <au id="25" intensity="B"/>  <!-- lips part: softly -->
  <au id="26" intensity="A"/>  <!-- jaw drop: a trace, the exhale -->
  <fap id="19" name="close_t_l_eyelid" value="130"/>  <!-- relaxed lids, a little lowered -->
  <fap id="20" name="close_t_r_eyelid" value="130"/>
</expression>
