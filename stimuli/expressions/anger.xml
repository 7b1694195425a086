<?xml version="1.0" encoding="UTF-8"?>
<!-- Anger: the EMFACS anger prototype AU4 + AU5 + AU7 + AU23 (Ekman, Friesen & Hager
     2002): brows lowered and drawn together, a visible upper-lid raise (the glare)
     with tensed lower lids, lips tightened and pressed (AU24 C) into a squared line. -->
<expression emotion="anger" version="1">
  <description>Glare with pressed lips: AU4 E + AU5 E + AU7 C + AU23 D + AU24 C + AU17 B</description>
  <au id="4" intensity="E"/>   <!-- brow lowerer -->
  <au id="5" intensity="E"/>   <!-- upper lid raiser -->
  <au id="7" intensity="C"/>   <!-- lid tightener -->
  <au id="23" intensity="D"/>  <!-- lip tightener -->
  <au id="24" intensity="C"/>  <!-- lip presser -->
  <au id="17" intensity="B"/>  <!-- chin raiser: the squared, pushed-up lower lip -->
  <skin blush="1"/>
</expression>
