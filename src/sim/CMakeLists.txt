add_library(kecra_sim STATIC mujoco_handlers.cpp scene.cpp)
target_link_libraries(kecra_sim PUBLIC kecra_core kecra_vocab mujoco::mujoco)
