add_library(meshfree_output
  atomic_file.cpp
  output_lock.cpp
  csv_writer.cpp
  json_summary.cpp
  vtk_series_writer.cpp
  checkpoint.cpp
  node_array_file.cpp
)
target_link_libraries(meshfree_output PUBLIC meshfree_parallel meshfree_adapt nlohmann_json::nlohmann_json
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOXML VTK::IOParallelXML VTK::ParallelMPI)
