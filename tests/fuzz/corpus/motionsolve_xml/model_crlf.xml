<?xml version="1.0" encoding="UTF-8"?>
<MotionSolve version="2021">
<Model>
  <!-- strut signals -->
  <Reference_Variable
     id = "30100100"
     label = "strut_force"
     type = "EXPRESSION"
     expr = "0"/>
  <Reference_Variable id="30100200" label="tub x &amp; z" type="EXPRESSION"
     expr="DX(30301011) &lt; 1"/>
  <Reference_Variable id="30100300" label="tub_rate" type="EXPRESSION"
     expr="VX(30301011)"></Reference_Variable>
  <Control_PlantInput id="1" label="Plant Input" num_element="1"
     variable_id_list="30100100"/>
  <Control_PlantOutput id="2" num_variable="2" variable_id_list="30100300, 30100200"/>
</Model>
</MotionSolve>
