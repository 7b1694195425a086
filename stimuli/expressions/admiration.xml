<?xml version="1.0" encoding="UTF-8"?>
<!-- Admiration: raised brows, widened eyes, lips parted in a slight smile (awe).
     Started from AU1 0.3 + AU2 0.3 + AU5 0.3 + AU12 0.4. -->
<expression emotion="admiration" version="1">
  <description>Awed smile: AU1 0.3 + AU2 0.3 + AU5 0.3 + AU12 0.4, lips parted</description>
  <fap id="3" name="open_jaw" value="80"/>
  <fap id="5" name="raise_b_midlip" value="-130"/>
  <fap id="6" name="stretch_l_cornerlip" value="25"/>
  <fap id="7" name="stretch_r_cornerlip" value="25"/>
  <fap id="12" name="raise_l_cornerlip" value="60"/>
  <fap id="13" name="raise_r_cornerlip" value="60"/>
  <fap id="19" name="close_t_l_eyelid" value="-150"/>
  <fap id="20" name="close_t_r_eyelid" value="-150"/>
  <fap id="31" name="raise_l_i_eyebrow" value="120"/>
  <fap id="32" name="raise_r_i_eyebrow" value="120"/>
  <fap id="33" name="raise_l_m_eyebrow" value="110"/>
  <fap id="34" name="raise_r_m_eyebrow" value="110"/>
  <fap id="35" name="raise_l_o_eyebrow" value="70"/>
  <fap id="36" name="raise_r_o_eyebrow" value="70"/>
  <fap id="52" name="raise_b_midlip_o" value="-70"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="45"/>
  <fap id="54" name="stretch_r_cornerlip_o" value="45"/>
  <fap id="59" name="raise_l_cornerlip_o" value="110"/>
  <fap id="60" name="raise_r_cornerlip_o" value="110"/>
</expression>
