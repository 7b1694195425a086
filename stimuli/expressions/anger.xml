<?xml version="1.0" encoding="UTF-8"?>
<!-- Anger: brows lowered and drawn together, upper lids raised and lower lids
     tensed (a glare), lips pressed, nostrils flared. Started from AU4 + AU5 + AU7 + AU23. -->
<expression emotion="anger" version="1">
  <description>AU4 + AU5 + AU7 + AU23, nostrils flared</description>
  <fap id="8" name="lower_t_lip_lm" value="-60"/>
  <fap id="9" name="lower_t_lip_rm" value="-60"/>
  <fap id="12" name="raise_l_cornerlip" value="-30"/>
  <fap id="13" name="raise_r_cornerlip" value="-30"/>
  <fap id="16" name="push_b_lip" value="-60"/>
  <fap id="17" name="push_t_lip" value="-120"/>
  <fap id="19" name="close_t_l_eyelid" value="-140"/>
  <fap id="20" name="close_t_r_eyelid" value="-140"/>
  <fap id="21" name="close_b_l_eyelid" value="300"/>
  <fap id="22" name="close_b_r_eyelid" value="300"/>
  <fap id="31" name="raise_l_i_eyebrow" value="-160"/>
  <fap id="32" name="raise_r_i_eyebrow" value="-160"/>
  <fap id="33" name="raise_l_m_eyebrow" value="-130"/>
  <fap id="34" name="raise_r_m_eyebrow" value="-130"/>
  <fap id="35" name="raise_l_o_eyebrow" value="-20"/>
  <fap id="36" name="raise_r_o_eyebrow" value="-20"/>
  <fap id="37" name="squeeze_l_eyebrow" value="75"/>
  <fap id="38" name="squeeze_r_eyebrow" value="75"/>
  <fap id="52" name="raise_b_midlip_o" value="150"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="-30"/>
  <fap id="54" name="stretch_r_cornerlip_o" value="-30"/>
  <fap id="57" name="raise_b_lip_lm_o" value="250"/>
  <fap id="58" name="raise_b_lip_rm_o" value="250"/>
  <fap id="61" name="stretch_l_nose" value="60"/>
  <fap id="62" name="stretch_r_nose" value="60"/>
  <skin blush="1"/>
</expression>
