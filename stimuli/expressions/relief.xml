<?xml version="1.0" encoding="UTF-8"?>
<!-- Relief: the release after a feared outcome does not happen (Ortony, Clore & Collins
     1988; Sweeny & Vohs 2012). Signature: the widely known depiction of relief, Unicode's
     "relieved face" (U+1F60C: eyes closed, a soft smile, brows relaxed with the inner
     ends a little raised), with a soft exhale mouth, the "phew". Composite: the upper
     lids let down until the eyes are nearly closed (FAPs 19/20 +900 IRISD: the margins
     meet over a dark line; eye closure, AU43, as FAPs), the inner brows a trace raised
     (AU1 B: the worry let go; brows never lowered, which would read as drowsy), a clear
     smile (AU12 E, no cheek raise) and the lips parted softly, the jaw barely let
     down, as in an exhalation (AU25 B + AU26 A). Satisfaction keeps the eyes open and the
     lips closed; admiration widens the eyes. Scherer's appraisal of goal conduciveness
     after an obstruction predicts the relaxation of the face. The head stays straight.
     Tried on 2026-12-22 with naive viewers in a photo recogniser's categories (8 images
     each): the head sinking (AU54 B) or tipped back (AU53 B) over the closed eyes, and
     AU12 C with AU1 C, read as asleep, weary or pained (neutral or sad, 4-8 of 8); this
     composition with AU12 D read as happy, 8 of 8, but a later viewer (blind set R)
     called it neutral in all three three-quarter views, where the near corner's rise
     is foreshortened: the smile is now at E (a clear smile; the closed eyes and parted
     lips keep it apart from satisfaction's). -->
<expression emotion="relief" version="1">
  <description>Relieved face, eyes closed, a smile and an exhale: AU1 B + AU12 E + AU25 B + AU26 A, eyes nearly closed</description>
  <au id="1" intensity="B"/>   <!-- inner brow raiser: a trace -->
  <au id="12" intensity="E"/>  <!-- lip corner puller: a clear smile -->
  <au id="25" intensity="B"/>  <!-- lips part: softly -->
  <au id="26" intensity="A"/>  <!-- jaw drop: a trace, the exhale -->
    <fap id="19" name="close_t_l_eyelid" value="900"/>  <!-- eyes nearly closed -->
  <fap id="20" name="close_t_r_eyelid" value="900"/>
</expression>
