ehsa_add_gtest(test_plant_fluid SOURCES test_fluid.cpp LIBS ehsa::plant LABELS plant)
ehsa_add_gtest(test_plant_loads SOURCES test_loads.cpp LIBS ehsa::plant LABELS plant)
ehsa_add_gtest(test_plant_params SOURCES test_params.cpp LIBS ehsa::plant LABELS plant)
ehsa_add_gtest(test_plant_servovalve SOURCES test_servovalve.cpp LIBS ehsa::plant LABELS plant)
