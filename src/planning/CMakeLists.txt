skyweave_add_component(planning
  SOURCES grid.cpp polygon_area.cpp connections.cpp tour.cpp metrics.cpp dls.cpp boustrophedon.cpp lkhd.cpp
          drones.cpp planner.cpp mission_export.cpp instances.cpp area_file.cpp
  PUBLIC_DEPS skyweave::core skyweave::mission
  PRIVATE_DEPS yaml-cpp
  TESTS grid_test.cpp tour_test.cpp planner_test.cpp optimum_test.cpp)
