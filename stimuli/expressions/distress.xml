<?xml version="1.0" encoding="UTF-8"?>
<!-- Distress (sadness): the EMFACS sadness prototype AU1 + AU4 + AU15 (Ekman, Friesen
     & Hager 2002), with a light chin raiser (AU17 B: the lower lip pushed up, the chin
     boss barely moved, so no chin dimpling), the outer brows sinking (the oblique brow of
     1 + 4) and heavy upper lids (the lid droop, AU41 of the 1978 manual, as FAPs 19/20). -->
<expression emotion="distress" version="1">
  <description>Oblique brows, corners down: AU1 E + AU4 C + AU15 E + AU17 B</description>
  <au id="1" intensity="E"/>   <!-- inner brow raiser -->
  <au id="4" intensity="C"/>   <!-- brow lowerer: the inner ends knit, the outer ends drop -->
  <au id="15" intensity="E"/>  <!-- lip corner depressor -->
  <au id="17" intensity="B"/>  <!-- chin raiser -->
  <fap id="35" name="raise_l_o_eyebrow" value="-60"/>  <!-- the outer brow sinks (oblique brow) -->
  <fap id="36" name="raise_r_o_eyebrow" value="-60"/>
  <fap id="19" name="close_t_l_eyelid" value="120"/>   <!-- heavy upper lids -->
  <fap id="20" name="close_t_r_eyelid" value="120"/>
  <skin pallor="0.6"/>
</expression>
