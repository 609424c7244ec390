!
!-------------------------- Default Units for Model ---------------------------!
!
defaults units  &
   length = mm  &
   angle = deg  &
   force = newton  &
   mass = kg  &
   time = sec
!
defaults units  &
   coordinate_system_type = cartesian  &
   orientation_type = body313
if condition = (! db_exists(".colors.COLOR_R202G209B237"))
color create  &
   color_name = .colors.COLOR_R202G209B237  &
   red_component = 0.7921568627
end
model create  &
   model_name = Load_Test  &
   title = "Adams View model name: MODEL_3"
data_element create variable  &
   variable_name = .Load_Test.Torque_rear  &
   adams_id = 1  &
   function = ""
data_element create variable  &
   variable_name = .Load_Test.Torque_front  &
   adams_id = 2  &
   function = "STEP(time, 0, 0, 1, 1)"
data_element create variable  &
   variable_name = .Load_Test.Controls_Plant_1.theta  &
   adams_id = 3
marker create  &
   marker_name = .Load_Test.ground.MARKER_2  &
   location = -309.0, -9.0, -128.75  &
   orientation = 0.0d, 90.0d, 0.0d
data_element create plant input  &
   plant_input_name = .Load_Test.PINPUT_1  &
   adams_id = 1  &
   variable_name =  &
      .Load_Test.Torque_front,  &
      .Load_Test.Torque_rear
data_element create plant output  &
   plant_output_name = .Load_Test.POUTPUT_1  &
   adams_id = 1  &
   variable_name = .Load_Test.Controls_Plant_1.theta
