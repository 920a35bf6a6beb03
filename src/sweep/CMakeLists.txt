# armbench_sweep: `armbench sweep`: many runs of cases over parameter grids, random samples and
# noise seeds, in process on threads, resumable, sharded, on Slurm (README.md). A layer above the
# experiment runner and below the app.
add_library(armbench_sweep STATIC
  sweep_spec.cpp
  sampling.cpp
  classification.cpp
  sweep_table.cpp
  sweep_point.cpp
  point_runner.cpp
  sweep_dir.cpp
  sweep_runner.cpp
  sweep_merge.cpp
  slurm_job.cpp
  sweep_sqlite.cpp)
# SQLite (Debian libsqlite3-dev): table.sqlite beside table.csv (sweep_sqlite.hpp).
find_package(SQLite3 REQUIRED)
target_include_directories(armbench_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench_sweep PUBLIC armbench_experiment PRIVATE SQLite::SQLite3 armbench_warnings)
