# Runs `isoquad mesh IN --layout LAYOUT -o OUT --report-json` and fails unless the report meets
# the T-shape targets that hold at the coarse resolution: pure quads, no inverted quad, no
# flipped map triangle, irregular vertices only at irregular layout nodes, scaled Jacobian
# min >= 0.3 and mean >= 0.9, distance max <= 0.5 % of the bounding-box diagonal.
execute_process(COMMAND ${MESH} mesh ${IN} --layout ${LAYOUT} -o ${OUT} --report-json --quiet
                OUTPUT_VARIABLE report RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "isoquad mesh failed (${rc})")
endif()
string(JSON pure GET "${report}" pure_quad_ratio)
string(JSON inverted GET "${report}" inverted)
string(JSON flipped GET "${report}" flipped_map_triangles)
string(JSON irregular GET "${report}" irregular_vertices)
string(JSON nodes GET "${report}" irregular_nodes)
string(JSON sjmin GET "${report}" scaled_jacobian_min)
string(JSON sjmean GET "${report}" scaled_jacobian_mean)
string(JSON dmax GET "${report}" distance_max_rel)
message(STATUS "pure ${pure} inverted ${inverted} flipped ${flipped} irregular ${irregular}/${nodes} SJ ${sjmin}/${sjmean} dmax ${dmax}")
if(NOT pure EQUAL 1 OR NOT inverted EQUAL 0 OR NOT flipped EQUAL 0 OR NOT irregular EQUAL nodes)
  message(FATAL_ERROR "topology targets missed")
endif()
if(sjmin LESS 0.3 OR sjmean LESS 0.9 OR dmax GREATER 0.005)
  message(FATAL_ERROR "quality targets missed")
endif()
