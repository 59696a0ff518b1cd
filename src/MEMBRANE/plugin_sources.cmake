# sources of the styles that membraneplugin.so carries (see membraneplugin.cpp)
set(MEMBRANE_PLUGIN_STYLE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/pair_gran_fazekas_history.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bond_membrane.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_membrane_contacts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_membrane_facets.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_membrane_nve.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_membrane_pressure.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_membrane_servo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_platen_contact.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_platen.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fix_platen_zcylinder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/platen_seal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compute_membrane_guard.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compute_membrane_outside.cpp
)
