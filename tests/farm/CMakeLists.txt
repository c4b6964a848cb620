# The render farm on a real one-node Slurm cluster (docs/farm.md): tests/farm/farm_test.sh starts it with
# scripts/slurm/local-cluster.sh, renders through sbatch and compares with a local render byte for byte.
# Needs root and slurm-wlm + munge; skips (exit 77) without them. Run alone: ctest -L farm.
option(FLYTHROUGH_FARM_TESTS "Register the Slurm farm test (starts local Slurm daemons as root)" ON)
if(FLYTHROUGH_FARM_TESTS)
  add_test(NAME farm_slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_test.sh $<TARGET_FILE:flythrough> ${PROJECT_SOURCE_DIR})
  # RUN_SERIAL: the cluster's daemons and /etc/slurm/slurm.conf are machine-wide, and llvmpipe wants the cores.
  set_tests_properties(farm_slurm PROPERTIES LABELS farm TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()

# The scripts' log and requeue rules without Slurm (stubs for flythrough and scontrol): label
# robustness, so it runs wherever the suite runs, not only with the daemons.
add_test(NAME farm_scripts_logs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/logs_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(farm_scripts_logs PROPERTIES LABELS robustness TIMEOUT 300)
