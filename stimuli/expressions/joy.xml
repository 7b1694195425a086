<?xml version="1.0" encoding="UTF-8"?>
<!-- Joy: a broad Duchenne smile at apex. EMFACS happiness prototype AU6 + AU12 (Ekman,
     Friesen & Hager 2002; Ekman, Davidson & Friesen 1990 on AU6 in enjoyment smiles),
     both at E: the cheeks raised and rounded, the lower lids pushed up (the eyes
     narrowed from below) and the crow's feet; the lips parted wide (AU25 E) with the
     upper lip lifted off the teeth (AU10 D) so the whole upper tooth row shows, the jaw
     a little open (AU26 B: a laughing smile, not a gape). -->
<expression emotion="joy" version="1">
  <description>Broad Duchenne smile, upper teeth showing: AU6 E + AU12 E + AU25 E + AU10 D + AU26 B</description>
  <au id="6" intensity="E"/>   <!-- cheek raiser -->
  <au id="12" intensity="E"/>  <!-- lip corner puller -->
  <au id="25" intensity="E"/>  <!-- lips part -->
  <au id="10" intensity="D"/>  <!-- upper lip raiser: the upper teeth show -->
  <au id="26" intensity="B"/>  <!-- jaw drop -->
</expression>
