<?xml version="1.0" encoding="UTF-8"?>
<!-- Fear: brows raised and drawn together, upper lids raised (white above the iris),
     lips stretched, jaw dropped. Started from AU1 + AU2 + AU4 + AU5 + AU20 + AU26. -->
<expression emotion="fear" version="1">
  <description>AU1 + AU2 + AU4 + AU5 + AU20 + AU26</description>
  <fap id="3" name="open_jaw" value="480"/>
  <fap id="4" name="lower_t_midlip" value="-60"/>
  <fap id="5" name="raise_b_midlip" value="-260"/>
  <fap id="6" name="stretch_l_cornerlip" value="60"/>
  <fap id="7" name="stretch_r_cornerlip" value="60"/>
  <fap id="12" name="raise_l_cornerlip" value="-40"/>
  <fap id="13" name="raise_r_cornerlip" value="-40"/>
  <fap id="19" name="close_t_l_eyelid" value="-330"/>
  <fap id="20" name="close_t_r_eyelid" value="-330"/>
  <fap id="21" name="close_b_l_eyelid" value="-40"/>
  <fap id="22" name="close_b_r_eyelid" value="-40"/>
  <fap id="31" name="raise_l_i_eyebrow" value="170"/>
  <fap id="32" name="raise_r_i_eyebrow" value="170"/>
  <fap id="33" name="raise_l_m_eyebrow" value="150"/>
  <fap id="34" name="raise_r_m_eyebrow" value="150"/>
  <fap id="35" name="raise_l_o_eyebrow" value="100"/>
  <fap id="36" name="raise_r_o_eyebrow" value="100"/>
  <fap id="37" name="squeeze_l_eyebrow" value="45"/>
  <fap id="38" name="squeeze_r_eyebrow" value="45"/>
  <fap id="52" name="raise_b_midlip_o" value="-150"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="90"/>
  <fap id="54" name="stretch_r_cornerlip_o" value="90"/>
  <fap id="57" name="raise_b_lip_lm_o" value="-140"/>
  <fap id="58" name="raise_b_lip_rm_o" value="-140"/>
  <fap id="59" name="raise_l_cornerlip_o" value="-60"/>
  <fap id="60" name="raise_r_cornerlip_o" value="-60"/>
  <skin pallor="1"/>
</expression>
