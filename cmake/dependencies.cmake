# Third-party libraries, all from Debian's packages (build.sh installs them).

find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(BZip2 REQUIRED)
find_package(pugixml REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(NOT CTAB_FUZZ)
  find_package(Qt5 5.12 REQUIRED COMPONENTS Widgets)
endif()

# OpenCV: core, imgproc, imgcodecs and videoio (video files, streams and cameras
# through its FFmpeg and V4L2 back-ends). Debian's per-module -dev packages carry no
# CMake config (that comes with the full libopencv-dev and its hundreds of packages),
# so look for the headers and libraries directly when find_package fails.
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio)
if(OpenCV_FOUND)
  add_library(ctab_opencv INTERFACE)
  target_include_directories(ctab_opencv INTERFACE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(ctab_opencv INTERFACE ${OpenCV_LIBS})
else()
  find_path(CTAB_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  add_library(ctab_opencv INTERFACE)
  target_include_directories(ctab_opencv INTERFACE ${CTAB_OPENCV_INCLUDE})
  foreach(module core imgproc imgcodecs videoio)
    find_library(CTAB_OPENCV_${module} opencv_${module} REQUIRED)
    target_link_libraries(ctab_opencv INTERFACE ${CTAB_OPENCV_${module}})
  endforeach()
endif()

if(CTAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(Qt5 5.12 REQUIRED COMPONENTS Test)
endif()
if(CTAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
