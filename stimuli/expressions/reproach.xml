<?xml version="1.0" encoding="UTF-8"?>
<!-- Reproach: disapproval of someone else's blameworthy act (Ortony, Clore & Collins
     1988). Composite: the brow lowerer and lid tightener that Scherer's component
     process model predicts for appraised norm violation (AU4 + AU7), a mouth pulled
     down and pressed (AU15 + AU17 + AU23, the "tight-lipped" disapproval), and the
     unilateral dimpler of contempt (AU14 on the left; Ekman & Friesen 1986, Matsumoto
     & Ekman 2004), kept without a lip-corner raise so it reads as disapproval, not
     amusement. Keltner (1995) and Rozin et al. (1999) place contempt with the
     moral "other-condemning" emotions. -->
<expression emotion="reproach" version="1">
  <description>Disapproval: AU4 B + AU7 D + AU14 E (left) + AU15 D + AU17 C + AU23 B</description>
  <au id="4" intensity="B"/>   <!-- brow lowerer: light, anger's is full -->
  <au id="7" intensity="D"/>   <!-- lid tightener: narrowed, evaluating eyes -->
  <au id="14" intensity="E" side="left"/>  <!-- dimpler, one-sided -->
  <au id="15" intensity="D"/>  <!-- lip corner depressor -->
  <au id="17" intensity="C"/>  <!-- chin raiser -->
  <au id="23" intensity="B"/>  <!-- lip tightener -->
  <skin blush="0.45"/>
</expression>
