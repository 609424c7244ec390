% Adams / MATLAB Interface - Release 2020.0.0
global ADAMS_sysdir; % used by setup_rtw_for_adams.m
global ADAMS_host; % used by start_adams_daemon.m
machine=computer;
datestr(now)
ADAMS_exec = '' ;
ADAMS_host = 'RIG-PC' ;
ADAMS_cwd ='C:\Users\rig\Washer Projects\washer\'  ;
ADAMS_prefix = 'washer' ;
ADAMS_static = 'no' ;
ADAMS_solver_type = 'C++' ;
ADAMS_version = '2020' ;
ADAMS_init = '' ;
ADAMS_inputs  = 'strut_left_tension!strut_right_tension' ;
ADAMS_outputs = 'strut_left_elongation!strut_right_elongation!strut_left_rate!strut_right_rate' ;
ADAMS_pinput = '.washer.ctrl_pinput' ;
ADAMS_poutput = '.washer.ctrl_poutput' ;
ADAMS_uy_ids  = [
                   101
                   102
                   103
                   104
                   105
                   106
                ] ;
ADAMS_mode   = 'non-linear' ;
disp( '%%%  INFO : ADAMS plant actuators names :' ) ;
% Adams / MATLAB Interface - Release 2020.0.0
