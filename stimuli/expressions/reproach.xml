<?xml version="1.0" encoding="UTF-8"?>
<!-- Reproach: disapproval of someone else's blameworthy act (Ortony, Clore & Collins
     1988). Composite: the brow lowerer and lid tightener that Scherer's component
     process model predicts for appraised norm violation (AU4 + AU7, both light: anger's
     are full and come with a lid raise), and the one-sided display of contempt: the
     left lip corner tightened and pulled up and in (AU14 + a light AU12 on the left;
     Ekman & Friesen 1986, Matsumoto & Ekman 2004), the right corner turned down (AU15
     on the right) with a light chin raiser (AU17), no pressed lips. Keltner (1995) and
     Rozin et al. (1999) place contempt with the moral "other-condemning" emotions. -->
<expression emotion="reproach" version="1">
  <description>Disapproval, one-sided: AU4 B + AU7 C + AU14 E (left) + AU12 B (left) + AU15 C (right) + AU17 B</description>
  <au id="4" intensity="B"/>   <!-- brow lowerer: light, anger's is full -->
  <au id="7" intensity="C"/>   <!-- lid tightener: narrowed, evaluating eyes -->
  <au id="14" intensity="E" side="left"/>  <!-- dimpler, one-sided -->
  <au id="12" intensity="B" side="left"/>  <!-- the tightened corner lifts a little -->
  <au id="15" intensity="C" side="right"/>  <!-- the other corner turns down -->
  <au id="17" intensity="B"/>  <!-- chin raiser -->
  <skin blush="0.35"/>
</expression>
