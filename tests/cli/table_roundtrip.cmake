# CSV -> .augtab -> CSV through `auger table convert` gives back the same text, L_m and the other
# metadata included (an L_m that is not the default 4 m, so a converter that drops it fails), and
# the C header holds the .augtab file's bytes, value for value, and its length.
set(csv ${DIR}/roundtrip.csv)
file(WRITE ${csv}
  "# L_m: 2.5\n"
  "# source: table_roundtrip.cmake\n"
  "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW,Q_std_tph\n"
  "160,70,75,20,2,0.1,0.01\n"
  "160,70,75,45,4.5,0.2125,0.015\n"
  "160,70,75,70,7,0.35,0.02\n")
execute_process(COMMAND ${AUGER} table convert ${csv} ${DIR}/roundtrip.augtab RESULT_VARIABLE r1)
execute_process(COMMAND ${AUGER} table convert ${DIR}/roundtrip.augtab ${DIR}/roundtrip_back.csv RESULT_VARIABLE r2)
execute_process(COMMAND ${AUGER} table header ${DIR}/roundtrip.augtab -o ${DIR}/roundtrip.h RESULT_VARIABLE r3)
if(NOT r1 EQUAL 0 OR NOT r2 EQUAL 0 OR NOT r3 EQUAL 0)
  message(FATAL_ERROR "auger table failed: ${r1} ${r2} ${r3}")
endif()
file(READ ${csv} original)
file(READ ${DIR}/roundtrip_back.csv back)
if(NOT back MATCHES "(^|\n)# L_m: 2.5\n")
  message(FATAL_ERROR "round trip lost or changed L_m: 2.5:\n${back}")
endif()
if(NOT original STREQUAL back)
  message(FATAL_ERROR "round trip changed the table:\n${original}\n---\n${back}")
endif()

# The header's bytes, in order, against the file's.
file(SIZE ${DIR}/roundtrip.augtab size)
file(READ ${DIR}/roundtrip.augtab file_hex HEX)
string(TOLOWER "${file_hex}" file_hex)
file(READ ${DIR}/roundtrip.h header)
string(REGEX MATCH "\\[[0-9]+\\] = \\{[^}]*\\}" array "${header}")
string(REGEX MATCHALL "0x[0-9a-fA-F][0-9a-fA-F]" bytes "${array}")
list(LENGTH bytes count)
if(NOT count EQUAL size)
  message(FATAL_ERROR "header holds ${count} bytes, the table ${size}")
endif()
string(REPLACE ";" "" header_hex "${bytes}")
string(REPLACE "0x" "" header_hex "${header_hex}")
string(TOLOWER "${header_hex}" header_hex)
if(NOT header_hex STREQUAL file_hex)
  message(FATAL_ERROR "the header's bytes differ from roundtrip.augtab's")
endif()
if(NOT header MATCHES "\\[${size}\\] = \\{" OR NOT header MATCHES "_len = ${size}u;")
  message(FATAL_ERROR "the header's array or length is not ${size}:\n${header}")
endif()
