<?xml version="1.0" encoding="UTF-8"?>
<!-- Fear: the EMFACS fear prototype AU1 + AU2 + AU4 + AU5 + AU20 + AU26 (Ekman, Friesen
     & Hager 2002): brows raised and drawn together (the flattened, straightened brow of
     1 + 2 + 4), upper lids raised showing white above the iris, lips stretched
     sideways, jaw dropped with the lips parted. -->
<expression emotion="fear" version="1">
  <description>AU1 E + AU2 D + AU4 C + AU5 E + AU20 D + AU25 C + AU26 D</description>
  <au id="1" intensity="E"/>   <!-- inner brow raiser -->
  <au id="2" intensity="D"/>   <!-- outer brow raiser -->
  <au id="4" intensity="C"/>   <!-- brow lowerer: draws the raised brows together -->
  <au id="5" intensity="E"/>   <!-- upper lid raiser -->
  <au id="20" intensity="D"/>  <!-- lip stretcher -->
  <au id="25" intensity="C"/>  <!-- lips part -->
  <au id="26" intensity="D"/>  <!-- jaw drop -->
  <skin pallor="1"/>
</expression>
