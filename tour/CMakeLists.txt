# The teaching tour (`hexproof tour`, docs/tour.md): small generated meshes, one idea of [SJ08]
# or [Xu18] each, with their texts, highlights and the index page.
file(GLOB HEXPROOF_TOUR_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(hexproof_tour ${HEXPROOF_TOUR_SOURCES})
target_link_libraries(hexproof_tour PUBLIC hexproof_reference hexproof_analysis hexproof_report nlohmann_json::nlohmann_json
  PRIVATE hexproof_warnings hexproof_generators)
