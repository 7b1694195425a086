<?xml version="1.0" encoding="UTF-8"?>
<!-- Distress (sadness): inner brows raised and drawn together, outer brows down,
     lip corners pulled down, chin raised, lids drooping. Started from AU1 + AU4 + AU15 + AU17. -->
<expression emotion="distress" version="1">
  <description>AU1 + AU4 + AU15 + AU17, drooping lids</description>
  <fap id="12" name="raise_l_cornerlip" value="-140"/>
  <fap id="13" name="raise_r_cornerlip" value="-140"/>
  <fap id="16" name="push_b_lip" value="80"/>
  <fap id="18" name="depress_chin" value="180"/>
  <fap id="19" name="close_t_l_eyelid" value="200"/>
  <fap id="20" name="close_t_r_eyelid" value="200"/>
  <fap id="31" name="raise_l_i_eyebrow" value="230"/>
  <fap id="32" name="raise_r_i_eyebrow" value="230"/>
  <fap id="33" name="raise_l_m_eyebrow" value="30"/>
  <fap id="34" name="raise_r_m_eyebrow" value="30"/>
  <fap id="35" name="raise_l_o_eyebrow" value="-100"/>
  <fap id="36" name="raise_r_o_eyebrow" value="-100"/>
  <fap id="37" name="squeeze_l_eyebrow" value="45"/>
  <fap id="38" name="squeeze_r_eyebrow" value="45"/>
  <fap id="52" name="raise_b_midlip_o" value="100"/>
  <fap id="59" name="raise_l_cornerlip_o" value="-260"/>
  <fap id="60" name="raise_r_cornerlip_o" value="-260"/>
  <skin pallor="0.6"/>
</expression>
