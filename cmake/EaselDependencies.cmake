# All third-party packages are Debian's (scripts/debian-packages.txt).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  IOImage IOLegacy IOXML IOGeometry IOPLY IOMINC ImagingCore FiltersCore FiltersGeneral CommonCore
  CommonDataModel)
find_package(DICOM REQUIRED)   # vtk-dicom
# Debian 12's OpenImageIO CMake config wants /usr/bin/iconvert and OpenCV: use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# minizip (zlib's contrib): TRX tractography files are zip archives (data/io/zip_archive.cpp).
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # with its GLFW and OpenGL 3 backends
# Debian's Python has vtk (peer benchmark) and glad (GL loader generation).
set(EASEL_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH "Debian python3 with vtk and glad")

if(EASEL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(EASEL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
