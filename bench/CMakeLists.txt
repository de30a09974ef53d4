add_subdirectory(throughput)
add_subdirectory(spheric)
add_subdirectory(impact)

# The validation report programs (docs/validation.md): one executable per report, all in
# build/<preset>/bench/validation/.
function(sph_add_report name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sph::sph sph_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/validation)
endfunction()

sph_add_report(sph_core_report validation/core_report.cpp)
sph_add_report(sph_laplace_report validation/laplace_report.cpp)
sph_add_report(sph_wetting_report validation/wetting_report.cpp)
sph_add_report(sph_oscillation_report validation/oscillation_report.cpp)
sph_add_report(sph_capillarity_report validation/capillarity_report.cpp)
sph_add_report(sph_sessile_remeasure validation/sessile_remeasure.cpp)
sph_add_report(sph_dry_spread_study validation/dry_spread_study.cpp)
sph_add_report(sph_wall_penetration_study validation/wall_penetration_study.cpp)
sph_add_report(sph_film_at_rest validation/film_at_rest.cpp)
# A particle snapshot as CSV, for post-processing scripts that have numpy but no HDF5 binding
# (bench/validation/sheet_thickness.py).
sph_add_report(sph_snapshot_csv validation/snapshot_to_csv.cpp)
target_link_libraries(sph_snapshot_csv PRIVATE sph::io)
# The crown of a batch case measured again on its snapshots or saves, with today's definitions.
sph_add_report(sph_crown_remeasure validation/crown_remeasure.cpp)
target_link_libraries(sph_crown_remeasure PRIVATE sph::io)
