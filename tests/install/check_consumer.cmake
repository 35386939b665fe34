# cmake -P script: install, check the installed Wireshark dissector, configure the consumer, build
# it, run it, then run the installed executables. Any failing step fails.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok\n${out}")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run_step("install" ${CMAKE_COMMAND} --install ${HIL_BINARY_DIR} --prefix ${prefix})
set(dissector ${prefix}/share/hilbench/wireshark/hilbench.lua)
file(READ ${HIL_SOURCE_DIR}/protocol/wireshark/hilbench.lua checked_in)
if(NOT EXISTS ${dissector})
  message(FATAL_ERROR "cmake --install did not install the Wireshark dissector at ${dissector}")
endif()
file(READ ${dissector} installed)
if(NOT installed STREQUAL checked_in)
  message(FATAL_ERROR "${dissector} differs from protocol/wireshark/hilbench.lua")
endif()
run_step("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run_step("build consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run_step("run consumer" ${WORK_DIR}/build/consumer)
# The executables keep their names in bin/, as in the build tree.
foreach(app hilbench hilemu)
  run_step("installed ${app} --help" ${prefix}/bin/${app} --help)
endforeach()
# The Python package from the fresh prefix alone: it imports from the prefix's site-packages (not
# from the build tree), builds a mission step, and its metadata there gives pytest the plugin.
if(PYTHON_EXECUTABLE)
  file(GLOB site_packages ${prefix}/lib/python3*/site-packages)
  run_step("installed hilbench package" ${CMAKE_COMMAND} -E env PYTHONPATH=${site_packages}
    PYTHONNOUSERSITE=1 ${PYTHON_EXECUTABLE} -c [=[
import hilbench, sys
from importlib.metadata import entry_points
from pathlib import Path
assert hilbench.__file__.startswith(sys.argv[1]), hilbench.__file__
site = Path(hilbench.__file__).parents[1]
plugin = [Path(ep.dist.locate_file("")) for ep in entry_points(group="pytest11")
          if ep.name == "hilbench.pytest_plugin"]
assert plugin == [site], plugin
step = hilbench.drive_forward(cm=10)
print(hilbench.__file__, step.name)
]=] ${prefix})
endif()
