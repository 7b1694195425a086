<?xml version="1.0" encoding="UTF-8"?>
<!-- Satisfaction: a contented closed-mouth smile with relaxed, slightly lowered lids.
     Started from AU6 0.8 + AU12 0.45, mouth closed. -->
<expression emotion="satisfaction" version="1">
  <description>Contented closed smile: AU6 0.8 + AU12 0.45, relaxed lids</description>
  <fap id="6" name="stretch_l_cornerlip" value="40"/>
  <fap id="7" name="stretch_r_cornerlip" value="40"/>
  <fap id="12" name="raise_l_cornerlip" value="75"/>
  <fap id="13" name="raise_r_cornerlip" value="75"/>
  <fap id="16" name="push_b_lip" value="40"/>
  <fap id="19" name="close_t_l_eyelid" value="170"/>
  <fap id="20" name="close_t_r_eyelid" value="170"/>
  <fap id="21" name="close_b_l_eyelid" value="130"/>
  <fap id="22" name="close_b_r_eyelid" value="130"/>
  <fap id="41" name="lift_l_cheek" value="80"/>
  <fap id="42" name="lift_r_cheek" value="80"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="60"/>
  <fap id="54" name="stretch_r_cornerlip_o" value="60"/>
  <fap id="59" name="raise_l_cornerlip_o" value="140"/>
  <fap id="60" name="raise_r_cornerlip_o" value="140"/>
</expression>
