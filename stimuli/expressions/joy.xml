<?xml version="1.0" encoding="UTF-8"?>
<!-- Joy: a Duchenne smile at apex. EMFACS happiness prototype AU6 + AU12 (Ekman,
     Friesen & Hager 2002; Ekman, Davidson & Friesen 1990 on AU6 in enjoyment smiles),
     lips parted (AU25) with the upper lip lifted (AU10 D) so the upper tooth row shows,
     the jaw a little open (AU26 A: a broad smile, not a gape, so the lower lip does not
     sag). AU6 raises the cheeks and the lower lids and drives the crow's feet. -->
<expression emotion="joy" version="1">
  <description>Duchenne smile, upper teeth showing: AU6 D + AU12 E + AU25 C + AU10 D + AU26 A</description>
  <au id="6" intensity="D"/>   <!-- cheek raiser -->
  <au id="12" intensity="E"/>  <!-- lip corner puller -->
  <au id="25" intensity="C"/>  <!-- lips part -->
  <au id="10" intensity="D"/>  <!-- upper lip raiser: the upper teeth show -->
  <au id="26" intensity="A"/>  <!-- jaw drop -->
</expression>
