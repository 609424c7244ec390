defaults units  &
   length = mm  &
   angle = deg  &
   force = newton  &
   time = sec
model create model_name = plant
data_element create variable  &
   variable_name = .plant.push  &
   adams_id = 1  &
   function = ""
data_element create variable variable_name = .plant.tilt adams_id = 2 &
   function = "RTOD*AZ(.plant.body.cm, ",  &
              ".plant.ground.origin)"
data_element create variable variable_name = .plant.angle adams_id = 3 &
   function = "AZ(.plant.body.cm)"
force create direct single_component_force  &
   single_component_force_name = .plant.actuator  &
   type_of_freedom = rotational  &
   function = "VARVAL(.plant.push)"
data_element create plant input plant_input_name = .plant.pin &
   variable_name = .plant.push
data_element create plant output plant_output_name = .plant.pout &
   variable_name = .plant.tilt, .plant.angle
