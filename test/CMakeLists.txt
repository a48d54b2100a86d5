# One folder per area; each registers its GoogleTest binaries with ctest.
include(GoogleTest)
foreach(sub common abi config urdf world scenario host fault model qp robots wblc adaptive locomotion viewer docs)
  add_subdirectory(${sub})
endforeach()
