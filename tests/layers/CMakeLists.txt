# The include and link rules between the layers (tests/layers/layer_rules_test.py).
add_test(NAME layers.include_and_link_rules
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layer_rules_test.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:swingplate-solve>)
