# SPDX-License-Identifier: MIT
# cmake -DGDB=... -DPROGRAM=... -DPRINTERS=... -P check_gdb.cmake
# Runs PROGRAM under gdb in batch mode with the hamilton printers sourced, stops in
# hamilton_gdb_stop(), prints main's locals, and requires every expected line below.
cmake_minimum_required(VERSION 3.25)
execute_process(
  COMMAND ${GDB} -batch -nx -ex "source ${PRINTERS}" -ex "break hamilton_gdb_stop" -ex run -ex up
          -ex "info locals" ${PROGRAM}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gdb exited with ${rc}: ${err}")
endif()
if(err MATCHES "Python Exception|Error while executing Python|No module named")
  message(FATAL_ERROR "the printer failed in gdb's Python: ${err}")
endif()
set(expected
  # float: shortest digits that read back to the float; axis and angle of the rotation
  "quarter_z = 0.70710677 \\+ 0i \\+ 0j \\+ 0.70710677k  \\[90 deg about \\(0, 0, 1\\)\\]"
  # double, w < 0: the angle of the same rotation in [0, 180] (q == -q)
  "negative = -0.5 - 0.5i \\+ 0.5j - 0.5k  \\[120 deg about \\(0.57735, -0.57735, 0.57735\\)\\]"
  "identity = 1 \\+ 0i \\+ 0j \\+ 0k  \\[identity rotation\\]"
  # a non-unit quaternion: the rotation of q / |q|, and |q|
  "scaled = 4 \\+ 0i \\+ 0j \\+ 3k  \\[73.7398 deg about \\(0, 0, 1\\), \\|q\\| = 5\\]"
  "point = \\(1, -2.5, 0.1\\)"
  # rows top to bottom although storage is column-major: rows(0, 1) = 5, rows(2, 0) = 0.25
  "rows = \\[\\[1, 5, 0\\], \\[0, 1, 0\\], \\[0.25, 0, 1\\]\\]"
  "transform = \\[\\[1, 0, 0, 7\\], \\[0, 1, 0, 8\\], \\[0, 0, 1, 9\\], \\[0, 0, 0, 1\\]\\]"
  "wide = 1 \\+ 0i \\+ 0j \\+ 0k  \\[identity rotation\\]")
set(missing 0)
foreach(line IN LISTS expected)
  if(NOT out MATCHES "${line}")
    message(SEND_ERROR "gdb did not print a line matching: ${line}")
    set(missing 1)
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "the hamilton gdb printers printed something else (output above)")
endif()
