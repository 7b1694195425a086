<?xml version="1.0" encoding="UTF-8"?>
<!-- Anger: the EMFACS anger prototype AU4 + AU5 + AU7 + AU23 (Ekman, Friesen & Hager
     2002) in its squared-mouth form (4 + 5 + 7 + 10 + 23 + 25; here with AU20 C, which
     draws the opening into a rectangle): brows lowered and drawn together, a hard glare:
     the upper lids raised less than fear's (AU5 C; at E the wide eyes read as alarm) and
     the lower lids fully tensed (AU7 E), the lips tightened (AU23) and
     parted with the upper lip raised (AU10) over clenched teeth (no jaw drop), the
     nostrils a little flared (AU38 C; more folds the skin beside the nose wing). -->
<expression emotion="anger" version="1">
  <description>Glare, squared mouth over clenched teeth: AU4 E + AU5 C + AU7 E + AU10 D + AU20 C + AU23 B + AU25 D + AU38 C</description>
  <au id="4" intensity="E"/>   <!-- brow lowerer -->
  <au id="5" intensity="C"/>   <!-- upper lid raiser: the glare, less than fear -->
  <au id="7" intensity="E"/>   <!-- lid tightener: the lower lids tensed -->
  <au id="10" intensity="D"/>  <!-- upper lip raiser: the teeth bared -->
  <au id="23" intensity="B"/>  <!-- lip tightener: the squared lips -->
  <au id="20" intensity="C"/>  <!-- lip stretcher: the mouth drawn into a rectangle -->
  <au id="25" intensity="D"/>  <!-- lips part -->
  <au id="38" intensity="C"/>  <!-- nostril dilator -->
  <skin blush="1"/>
</expression>
