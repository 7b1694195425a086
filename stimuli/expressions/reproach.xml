<?xml version="1.0" encoding="UTF-8"?>
<!-- Reproach: disapproval of someone else's blameworthy act (Ortony, Clore & Collins
     1988). Composite: the light brow lowerer and lid tightener that Scherer's component
     process model predicts for an appraised norm violation (AU4 B + AU7 B; anger's are
     full and come with an upper-lid raise), upper lids a little lowered (looking down on
     the other), the one-sided lip corner of contempt (AU14 E + a light AU12 on the left;
     Ekman & Friesen 1986, Matsumoto & Ekman 2004) and a disapproving mouth: the chin
     raised, pushing the lower lip up into a pout (AU17 C), the right corner a little
     down (AU15 B). No cheek raise (not amusement), a light flush (anger's is full). Keltner
     (1995) and Rozin et al. (1999) place contempt with the other-condemning emotions. -->
<expression emotion="reproach" version="1">
  <description>Disapproval, one-sided: AU4 B + AU7 B + AU14 E (left) + AU12 B (left) + AU15 B (right) + AU17 C, lids lowered</description>
  <au id="4" intensity="B"/>   <!-- brow lowerer: light, anger's is full -->
  <au id="7" intensity="B"/>   <!-- lid tightener: narrowed, evaluating eyes -->
  <au id="14" intensity="E" side="left"/>  <!-- dimpler, one-sided -->
  <au id="12" intensity="B" side="left"/>  <!-- the tightened corner lifts a little -->
  <au id="15" intensity="B" side="right"/>  <!-- the other corner turns down -->
  <au id="17" intensity="C"/>  <!-- chin raiser: the pout -->
  <fap id="19" name="close_t_l_eyelid" value="110"/>  <!-- lids lowered: looking down on -->
  <fap id="20" name="close_t_r_eyelid" value="110"/>
  <skin blush="0.35"/>  <!-- indignation: a light flush, anger's is full -->
</expression>
