# The documentation's checks: every scenario field that `mrcov scenario --print-default` prints is
# documented in docs/model.md. In the unit tier (the sanitizer tier in a sanitizer build, as
# mrcov_test labels its tests).
set(label unit)
if(MRCOV_SANITIZE)
  set(label sanitizer)
endif()
add_test(NAME ModelDocTest.EveryDefaultFieldIsDocumented
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/model_fields_test.py $<TARGET_FILE:mrcov>
                 ${PROJECT_SOURCE_DIR}/docs/model.md)
set_tests_properties(ModelDocTest.EveryDefaultFieldIsDocumented PROPERTIES LABELS ${label})
