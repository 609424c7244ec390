model create model_name = M
data_element create plant output  &   
! the outputs

   plant_output_name = .M.PO  &  ! a trailing comment
   , adams_id = 2 &	
   variable_name = .M.y1, .M.y2
data_element create variable variable_name = .M.y1
if condition = (! db_exists("x"))
data_element create variable variable_name = .M.y2