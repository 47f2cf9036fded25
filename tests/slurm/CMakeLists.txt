# scripts/slurm-batch on a real single-node Slurm on localhost
# (slurm_batch_test.sh). Registered where it can run: Slurm's daemons and
# commands installed, and CMake run as root (slurmd starts jobs as their
# users). scripts/test installs them when it runs as root.
find_program(ROBOFLOW_MUNGED munged PATHS /usr/sbin /sbin)
find_program(ROBOFLOW_SLURMCTLD slurmctld PATHS /usr/sbin /sbin)
find_program(ROBOFLOW_SLURMD slurmd PATHS /usr/sbin /sbin)
find_program(ROBOFLOW_SBATCH sbatch)
execute_process(COMMAND id -u OUTPUT_VARIABLE roboflow_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(ROBOFLOW_MUNGED AND ROBOFLOW_SLURMCTLD AND ROBOFLOW_SLURMD AND ROBOFLOW_SBATCH AND roboflow_uid STREQUAL "0")
  add_test(NAME slurm_batch_localhost
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_batch_test.sh $<TARGET_FILE:roboflow> ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_batch_localhost PROPERTIES TIMEOUT 900 LABELS slurm)
else()
  message(STATUS "slurm_batch_localhost not registered: it needs root and munged, slurmctld, slurmd, sbatch "
    "(Debian: munge slurmctld slurmd slurm-client; scripts/test installs them as root)")
endif()
