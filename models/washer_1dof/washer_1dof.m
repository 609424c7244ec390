% Adams / MATLAB Interface - Release 2020.0.0
global ADAMS_sysdir; % used by setup_rtw_for_adams.m
global ADAMS_host; % used by start_adams_daemon.m
machine=computer;
datestr(now)
if strcmp(machine, 'GLNXA64')
   arch = 'linux64';
elseif strcmp(machine, 'PCWIN64')
   arch = 'win64';
else
   disp( '%%% Error : Platform unknown or unsupported by Adams Controls.' ) ;
   arch = 'unknown_or_unsupported';
   return
end
if strcmp(arch,'win64')
   [flag, topdir] = system('adams2020 -top');
   if flag == 0
      temp_str=strcat(topdir, '/controls/', arch);
      addpath(temp_str)
      ADAMS_sysdir = strcat(topdir, '');
   else
      addpath( 'C:\MSC~1.SOF\Adams\2020\controls\win64' ) ;
      ADAMS_sysdir = 'C:\MSC~1.SOF\Adams\2020\' ;
   end
end
ADAMS_exec = '' ;
ADAMS_host = 'RIG-PC' ;
ADAMS_cwd ='C:\Users\rig\Washer Projects\washer_1dof'  ;
ADAMS_prefix = 'washer_1dof' ;
ADAMS_static = 'no' ;
ADAMS_solver_type = 'C++' ;
ADAMS_version = '2020' ;
if exist([ADAMS_prefix,'.adm']) == 0
   disp( '%%% Warning : missing Adams plant model file(.adm).' ) ;
end
ADAMS_init = '' ;
ADAMS_inputs  = 'strut_force' ;
ADAMS_outputs = 'tub_disp' ;
ADAMS_pinput = '.washer_1dof.ctrl_pinput' ;
ADAMS_poutput = '.washer_1dof.ctrl_poutput' ;
ADAMS_uy_ids  = [
                   1
                   2
                ] ;
ADAMS_mode   = 'non-linear' ;
tmp_in  = decode( ADAMS_inputs  ) ;
tmp_out = decode( ADAMS_outputs ) ;
disp( '%%%  INFO : ADAMS plant actuators names :' ) ;
disp( [int2str([1:size(tmp_in,1)]'),blanks(size(tmp_in,1))',tmp_in] ) ;
disp( '%%%  INFO : ADAMS plant sensors   names :' ) ;
disp( [int2str([1:size(tmp_out,1)]'),blanks(size(tmp_out,1))',tmp_out] ) ;
clear tmp_in tmp_out ;
% Adams / MATLAB Interface - Release 2020.0.0
