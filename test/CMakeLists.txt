# One folder per area; each registers its GoogleTest binaries with ctest.
include(GoogleTest)
foreach(sub common abi world scenario host model qp robots wblc adaptive locomotion viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
