# sph::io: the only target that sees nlohmann-json and HDF5. Case files → CaseConfig,
# HDF5/XDMF snapshots, checkpoints.
add_library(sph_io
  case_reader.cpp
  impact_reader.cpp
  hdf5_file.cpp
  snapshot_writer.cpp
  checkpoint.cpp
  outcome_state.cpp
)
add_library(sph::io ALIAS sph_io)
target_link_libraries(sph_io
  PUBLIC sph::sph nlohmann_json::nlohmann_json sph_hdf5
  PRIVATE sph_warnings)
set_target_properties(sph_io PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME io)

install(TARGETS sph_io EXPORT sphTargets)
