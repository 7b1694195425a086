<?xml version="1.0" encoding="UTF-8"?>
<!-- Joy: a Duchenne smile with parted lips. Started from FACS AU6 (cheek raiser)
     + AU12 (lip corner puller) + AU25 (lips part); magnitudes tuned on the renders. -->
<expression emotion="joy" version="1">
  <description>Duchenne smile, lips parted: AU6 + AU12 + AU25</description>
  <fap id="3" name="open_jaw" value="90"/>
  <fap id="4" name="lower_t_midlip" value="-70"/>
  <fap id="5" name="raise_b_midlip" value="-200"/>
  <fap id="6" name="stretch_l_cornerlip" value="70"/>
  <fap id="7" name="stretch_r_cornerlip" value="70"/>
  <fap id="12" name="raise_l_cornerlip" value="130"/>
  <fap id="13" name="raise_r_cornerlip" value="130"/>
  <fap id="19" name="close_t_l_eyelid" value="70"/>
  <fap id="20" name="close_t_r_eyelid" value="70"/>
  <fap id="21" name="close_b_l_eyelid" value="190"/>
  <fap id="22" name="close_b_r_eyelid" value="190"/>
  <fap id="41" name="lift_l_cheek" value="110"/>
  <fap id="42" name="lift_r_cheek" value="110"/>
  <fap id="51" name="lower_t_midlip_o" value="-50"/>
  <fap id="52" name="raise_b_midlip_o" value="-130"/>
  <fap id="53" name="stretch_l_cornerlip_o" value="110"/>
  <fap id="54" name="stretch_r_cornerlip_o" value="110"/>
  <fap id="57" name="raise_b_lip_lm_o" value="-90"/>
  <fap id="58" name="raise_b_lip_rm_o" value="-90"/>
  <fap id="59" name="raise_l_cornerlip_o" value="250"/>
  <fap id="60" name="raise_r_cornerlip_o" value="250"/>
</expression>
