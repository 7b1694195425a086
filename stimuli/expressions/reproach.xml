<?xml version="1.0" encoding="UTF-8"?>
<!-- Reproach (disapproval, contempt-like): a slight frown, narrowed eyes, pressed
     lips and a one-sided tightening of the left lip corner.
     Started from AU4 0.3 + AU7 0.5 + AU23 0.5 + unilateral AU14. -->
<expression emotion="reproach" version="1">
  <description>AU4 0.3 + AU7 0.5 + AU23 0.5 + left AU14</description>
  <fap id="6" name="stretch_l_cornerlip" value="30"/>
  <fap id="12" name="raise_l_cornerlip" value="80"/>
  <fap id="13" name="raise_r_cornerlip" value="-40"/>
  <fap id="17" name="push_t_lip" value="-60"/>
  <fap id="19" name="close_t_l_eyelid" value="90"/>
  <fap id="20" name="close_t_r_eyelid" value="90"/>
  <fap id="21" name="close_b_l_eyelid" value="170"/>
  <fap id="22" name="close_b_r_eyelid" value="170"/>
  <fap id="31" name="raise_l_i_eyebrow" value="-60"/>
  <fap id="32" name="raise_r_i_eyebrow" value="-60"/>
  <fap id="33" name="raise_l_m_eyebrow" value="-30"/>
  <fap id="34" name="raise_r_m_eyebrow" value="-30"/>
  <fap id="37" name="squeeze_l_eyebrow" value="25"/>
  <fap id="38" name="squeeze_r_eyebrow" value="25"/>
  <fap id="52" name="raise_b_midlip_o" value="60"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="160"/>
  <fap id="57" name="raise_b_lip_lm_o" value="120"/>
  <fap id="58" name="raise_b_lip_rm_o" value="120"/>
  <fap id="59" name="raise_l_cornerlip_o" value="220"/>
  <fap id="60" name="raise_r_cornerlip_o" value="-60"/>
  <skin blush="0.45"/>
</expression>
