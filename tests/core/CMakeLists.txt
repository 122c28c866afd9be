relievo_add_test(relievo_core_test
  SOURCES rng_test.cpp image_test.cpp png_test.cpp file_io_test.cpp parallel_test.cpp printable_test.cpp geometry_test.cpp
          srgb_test.cpp
  DEPENDS relievo_core)
