<MotionSolve><Model>
<Reference_Variable id="5" label="a"/>
<Reference_Variable id="6" label="b"/>
<Control_PlantOutput id="1" variable_id_list="5" label="first"/>
<Control_PlantOutput id="2" variable_id_list="6 5"/>
<Control_PlantInput id="3" num_element="1" variable_id_list="6"/>
<Param_Linear id="9" poutput_id="1" pinput_id="3"/>
<![CDATA[ <x> ]]>
</Model></MotionSolve>
