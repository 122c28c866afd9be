relievo_add_library(core
  SOURCES blur.cpp rng.cpp progress.cpp file_io.cpp png.cpp report.cpp memory.cpp printable.cpp shell.cpp
  DEPENDS glm::glm nlohmann_json::nlohmann_json Threads::Threads)
target_link_libraries(relievo_core PRIVATE PkgConfig::STB)
