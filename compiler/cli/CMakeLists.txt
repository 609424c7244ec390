# One file per subcommand (and the option groups they share).
target_sources(rtmor PRIVATE
  main.cpp
  load_options.cpp
  reduction_path.cpp
  reduction_report.cpp
  adi_options.cpp
  command_info.cpp
  command_convert.cpp
  command_hsv.cpp
  command_reduce.cpp
  command_discretize.cpp
  command_compile.cpp
  command_compare.cpp
  command_norm.cpp
)
