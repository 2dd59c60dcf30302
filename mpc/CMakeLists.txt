stride_library(mpc
  src/closed_loop.cpp
  src/controller.cpp
  src/disturbance_observer.cpp
  src/horizon_shift.cpp
  src/mpc_keys.cpp
  src/plan.cpp
  src/task_criterion.cpp
  src/plant.cpp
  src/reference_replanner.cpp
  src/rollout.cpp
)
# Eigen is header-only and used inside the sources alone: nothing for users to find.
find_package(Threads REQUIRED)
target_link_libraries(stride_mpc PUBLIC stride::strategies PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> Threads::Threads)
