<?xml version="1.0" encoding="UTF-8"?>
<!-- Distress (sadness): the EMFACS sadness prototype AU1 + AU4 + AU15 (Ekman, Friesen
     & Hager 2002) with the corners pulled down (AU15 D) and a trace of the chin raiser
     (AU17 A: the lower lip pushed up a little; at B with AU15 E the lower lip bulged into
     a pout with a crease that read as a fold in the mesh), the outer brows sinking (the oblique brow of
     1 + 4) and heavy upper lids (the lid droop, AU41 of the 1978 manual, as FAPs 19/20). -->
<expression emotion="distress" version="1">
  <description>Oblique brows, corners down: AU1 E + AU4 C + AU15 D + AU17 A</description>
  <au id="1" intensity="E"/>   <!-- inner brow raiser -->
  <au id="4" intensity="C"/>   <!-- brow lowerer: the inner ends knit, the outer ends drop -->
  <au id="15" intensity="D"/>  <!-- lip corner depressor -->
  <au id="17" intensity="A"/>  <!-- chin raiser -->
  <fap id="35" name="raise_l_o_eyebrow" value="-60"/>  <!-- the outer brow sinks (oblique brow) -->
  <fap id="36" name="raise_r_o_eyebrow" value="-60"/>
  <fap id="19" name="close_t_l_eyelid" value="120"/>   <!-- heavy upper lids -->
  <fap id="20" name="close_t_r_eyelid" value="120"/>
  <skin pallor="0.6"/>
</expression>
