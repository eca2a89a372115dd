# The plant page in a real browser: headless Chromium opens the page served from a replayed
# sample database, reads the plotted series, the suggested speed and the latest event from the
# DOM and takes a screenshot (build/browser-test/). Skipped (exit 77) where Chromium is absent.
if(TARGET auger AND TARGET auger_web)
  add_test(NAME browser_plant_page
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plant_page.sh $<TARGET_FILE:auger> ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR}/browser-test)
  set_tests_properties(browser_plant_page PROPERTIES LABELS "browser" TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
