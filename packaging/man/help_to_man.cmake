# Turns the programs' own help into roff man pages, so the pages never drift from the options:
#   cmake -DMAGCAL=bin/magcal -DSIM=bin/magcal-sim [-DWORKSTATION=bin/magcal-workstation]
#         -DVERSION=0.1.0 -DOUT_DIR=dir -P help_to_man.cmake
# magcal.1 holds `magcal help` and `magcal help COMMAND` of every command; magcal-sim.1 and
# magcal-workstation.1 hold their --help text.
cmake_minimum_required(VERSION 3.22)
string(TIMESTAMP MAN_DATE "%Y-%m-%d" UTC)  # honours SOURCE_DATE_EPOCH for reproducible packages

function(run_help out)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE text ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help_to_man: '${ARGN}' failed (${rc}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Text to roff: backslashes and minus signs escaped, lines that start with a control character
# protected, so option names survive copy and paste.
function(roff out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(REGEX REPLACE "\n+$" "" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(verbatim out text)
  roff(body "${text}")
  set(${out} ".nf\n${body}\n.fi\n" PARENT_SCOPE)
endfunction()

set(SEE_ALSO_ALL "magcal" "magcal-workstation" "magcal-sim")
function(see_also out self)
  set(refs "")
  foreach(page ${SEE_ALSO_ALL})
    if(NOT page STREQUAL self)
      string(REPLACE "-" "\\-" escaped "${page}")
      list(APPEND refs ".BR ${escaped} (1)")
    endif()
  endforeach()
  list(JOIN refs ",\n" joined)
  set(${out} ".SH SEE ALSO\n${joined}\n" PARENT_SCOPE)
endfunction()

function(header out name summary)
  string(TOUPPER "${name}" upper)
  string(REPLACE "-" "\\-" escaped "${name}")
  roff(summary_roff "${summary}")
  set(${out}
      ".TH ${upper} 1 \"${MAN_DATE}\" \"MagCal Workstation ${VERSION}\" \"MagCal Workstation\"\n.SH NAME\n${escaped} \\- ${summary_roff}\n"
      PARENT_SCOPE)
endfunction()

# ---- magcal.1 ----------------------------------------------------------------------------------
run_help(overview ${MAGCAL} help)
string(REGEX MATCH "^magcal [^ ]+ - ([^\n]*)" _ "${overview}")
set(summary "${CMAKE_MATCH_1}")
header(page magcal "${summary}")
string(APPEND page ".SH SYNOPSIS\n.B magcal\n.I COMMAND\n.RI [ options ]\n.br\n.B magcal help\n.RI [ COMMAND ]\n.br\n.B magcal \\-\\-version\n")
string(APPEND page ".SH DESCRIPTION\nThe command line of MagCal Workstation. Each command below is shown with the text\n.B magcal help\n.I COMMAND\nprints.\n")
verbatim(block "${overview}")
string(APPEND page ".PP\n${block}.SH COMMANDS\n")
string(REGEX MATCHALL "\n  [a-z][a-z0-9-]* +[^\n]*" command_lines "${overview}")
if(NOT command_lines)
  message(FATAL_ERROR "help_to_man: no commands found in 'magcal help'")
endif()
foreach(line ${command_lines})
  string(REGEX MATCH "^\n  ([a-z][a-z0-9-]*) +(.*)$" _ "${line}")
  set(command "${CMAKE_MATCH_1}")
  roff(command_summary "${CMAKE_MATCH_2}")
  run_help(usage ${MAGCAL} help ${command})
  verbatim(block "${usage}")
  string(REPLACE "-" "\\-" command_roff "${command}")
  string(APPEND page ".SS ${command_roff}\n${command_summary}\n.PP\n${block}")
endforeach()
string(APPEND page ".SH EXIT STATUS\n.TP\n0\nsuccess\n.TP\n1\nfailure (for example a verdict that failed; the output file is still written)\n.TP\n2\nbad input: the message names file, line and problem, and nothing is left half written\n.TP\n64\nusage error\n")
string(APPEND page ".SH ENVIRONMENT\n.TP\n.B MAGCAL_RESOURCES\nfolder holding wmm/WMM2025.COF; without it the coefficients compiled into the program are used\n(the package installs them in /usr/share/magcal/wmm).\n")
see_also(refs magcal)
string(APPEND page "${refs}")
file(WRITE ${OUT_DIR}/magcal.1 "${page}")

# ---- magcal-sim.1 ------------------------------------------------------------------------------
run_help(sim_help ${SIM} --help)
header(page magcal-sim "simulated micro-AHRS and reference IMU on pseudo-terminals or TCP ports")
verbatim(block "${sim_help}")
string(APPEND page ".SH SYNOPSIS\n.B magcal\\-sim\n.RI [ options ]\n.SH DESCRIPTION\nThe usage text of\n.BR \"magcal\\-sim \\-\\-help\" :\n.PP\n${block}")
see_also(refs magcal-sim)
string(APPEND page "${refs}")
file(WRITE ${OUT_DIR}/magcal-sim.1 "${page}")

# ---- magcal-workstation.1 ----------------------------------------------------------------------
if(WORKSTATION)
  set(ENV{QT_QPA_PLATFORM} offscreen)  # --help needs no display
  run_help(gui_help ${WORKSTATION} --help)
  string(REPLACE "${WORKSTATION}" "magcal-workstation" gui_help "${gui_help}")  # Qt prints argv[0]
  header(page magcal-workstation "the MagCal Workstation calibration GUI")
  verbatim(block "${gui_help}")
  string(APPEND page ".SH SYNOPSIS\n.B magcal\\-workstation\n.RI [ options ]\n.SH DESCRIPTION\nThe desktop application: connect the AHRS (and a reference IMU if there is one), collect,\nfit, validate, write the calibration back and report. Its options, as\n.B magcal\\-workstation \\-\\-help\nprints them:\n.PP\n${block}")
  see_also(refs magcal-workstation)
  string(APPEND page "${refs}")
  file(WRITE ${OUT_DIR}/magcal-workstation.1 "${page}")
endif()
