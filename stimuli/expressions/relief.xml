<?xml version="1.0" encoding="UTF-8"?>
<!-- Relief: lids lowered, lips parted as in an exhaled sigh, a slight smile, the
     inner brows a little raised. Started from AU43 0.25 + parted lips + AU12 0.4. -->
<expression emotion="relief" version="1">
  <description>Sigh of relief: AU43 0.25 + AU25 + AU12 0.4, inner brows up a little</description>
  <fap id="3" name="open_jaw" value="110"/>
  <fap id="4" name="lower_t_midlip" value="-30"/>
  <fap id="5" name="raise_b_midlip" value="-160"/>
  <fap id="12" name="raise_l_cornerlip" value="55"/>
  <fap id="13" name="raise_r_cornerlip" value="55"/>
  <fap id="19" name="close_t_l_eyelid" value="330"/>
  <fap id="20" name="close_t_r_eyelid" value="330"/>
  <fap id="21" name="close_b_l_eyelid" value="60"/>
  <fap id="22" name="close_b_r_eyelid" value="60"/>
  <fap id="31" name="raise_l_i_eyebrow" value="60"/>
  <fap id="32" name="raise_r_i_eyebrow" value="60"/>
  <fap id="52" name="raise_b_midlip_o" value="-80"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="35"/>
  <fap id="54" name="stretch_r_cornerlip_o" value="35"/>
  <fap id="59" name="raise_l_cornerlip_o" value="100"/>
  <fap id="60" name="raise_r_cornerlip_o" value="100"/>
</expression>
