# Install rules for ERS's shipped resources (binaries are installed by their own targets):
# the trained model bundles, the console's .desktop file and its icon.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/models")
  install(DIRECTORY models DESTINATION ${CMAKE_INSTALL_DATADIR}/ers)
endif()
install(FILES ers-console.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES icons/ers-console.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES icons/ers-console.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/128x128/apps)
