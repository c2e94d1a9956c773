# zermelo_core: the Qt-free numerical library (Eigen, Boost.Odeint, muParser), in parts: the same
# folders under include/zermelo/ (the public headers) and src/ (the sources and private headers).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(muparser REQUIRED)
# The wind files' binary formats: NetCDF (libnetcdf-dev) and GRIB (libeccodes-dev), through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)
# Debian's eccodes.pc names an include folder that is not there: the library and its header by hand.
find_library(ECCODES_LIBRARY eccodes REQUIRED)
find_path(ECCODES_INCLUDE_DIR eccodes.h PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE} REQUIRED)

# base: the types, the scenario and its validation, the no-fly zones, the solution, diagnostics as data, the allocator, library versions
set(ZERMELO_CORE_BASE
  include/zermelo/base/allocator.hpp
  include/zermelo/base/diagnostic.hpp
  include/zermelo/base/library_versions.hpp
  include/zermelo/base/obstacles.hpp
  include/zermelo/base/scenario.hpp
  include/zermelo/base/solution.hpp
  include/zermelo/base/types.hpp
  src/base/allocator.cpp
  src/base/diagnostic.cpp
  src/base/library_versions.cpp
  src/base/obstacles.cpp
  src/base/scenario.cpp
  src/base/solution.cpp
)
# fields: the wind fields: the presets and their one registry, typed expressions, winds on grids read from files, curvature by differences, the dispatch to the final classes
set(ZERMELO_CORE_FIELDS
  include/zermelo/fields/expression_field.hpp
  include/zermelo/fields/gridded_field.hpp
  include/zermelo/fields/time_fields.hpp
  include/zermelo/fields/wind_field.hpp
  include/zermelo/fields/wind_file.hpp
  src/fields/expression_field.cpp
  src/fields/field_dispatch.hpp
  src/fields/gridded_field.cpp
  src/fields/time_fields.cpp
  src/fields/wind_curvature.cpp
  src/fields/wind_field.cpp
  src/fields/wind_file.cpp
  src/fields/wind_grib.cpp
  src/fields/wind_netcdf.cpp
  src/fields/wind_readers.hpp
)
# numerics: the extremal equations, their integration and steppers, the task pool
set(ZERMELO_CORE_NUMERICS
  include/zermelo/numerics/dynamics.hpp
  include/zermelo/numerics/integrate.hpp
  include/zermelo/numerics/tolerances.hpp
  src/numerics/dynamics.cpp
  src/numerics/integrate.cpp
  src/numerics/sampled_integration.hpp
  src/numerics/steppers.hpp
  src/numerics/task_pool.cpp
  src/numerics/task_pool.hpp
)
# closed_form: the closed forms: calm and uniform wind, the linear shear
set(ZERMELO_CORE_CLOSED_FORM
  include/zermelo/closed_form/closed_form.hpp
  src/closed_form/closed_form.cpp
  src/closed_form/shear_extremal.hpp
)
# search: the solvers: the dispatcher, shooting, the front search in its stages (rays, cells, Newton, rounds)
set(ZERMELO_CORE_SEARCH
  include/zermelo/search/solver.hpp
  src/search/front_cells.hpp
  src/search/front_interval.cpp
  src/search/front_interval.hpp
  src/search/front_newton.hpp
  src/search/front_rays.hpp
  src/search/front_search.cpp
  src/search/front_search.hpp
  src/search/shooting.cpp
  src/search/solver.cpp
  src/search/solver_detail.hpp
  src/search/zone_certificate.cpp
  src/search/zone_certificate.hpp
  src/search/zone_search.cpp
  src/search/zone_search.hpp
)
# theory: conjugate points, the classification of extremals, the caustic and the cut locus
set(ZERMELO_CORE_THEORY
  include/zermelo/theory/caustic.hpp
  include/zermelo/theory/conjugate.hpp
  src/theory/caustic.cpp
  src/theory/classify.cpp
  src/theory/conjugate.cpp
)
# value: the value function: the grid solver, the time-to-go map, contours, the near-optimal corridor
set(ZERMELO_CORE_VALUE
  include/zermelo/value/contour.hpp
  include/zermelo/value/corridor.hpp
  include/zermelo/value/enclosure.hpp
  include/zermelo/value/grid_solver.hpp
  include/zermelo/value/time_to_go_map.hpp
  src/value/contour.cpp
  src/value/corridor.cpp
  src/value/enclosure.cpp
  src/value/grid_in_time.hpp
  src/value/grid_solver.cpp
  src/value/time_to_go_map.cpp
)
# flights: families of extremals, wavefronts, the baseline strategies
set(ZERMELO_CORE_FLIGHTS
  include/zermelo/flights/baselines.hpp
  include/zermelo/flights/families.hpp
  include/zermelo/flights/wavefronts.hpp
  src/flights/baselines.cpp
  src/flights/boundary_flight.hpp
  src/flights/diffraction.cpp
  src/flights/diffraction.hpp
  src/flights/families.cpp
  src/flights/family_member.cpp
  src/flights/family_member.hpp
  src/flights/straight_track.hpp
  src/flights/wavefronts.cpp
)

add_library(zermelo_core STATIC
  ${ZERMELO_CORE_BASE}
  ${ZERMELO_CORE_FIELDS}
  ${ZERMELO_CORE_NUMERICS}
  ${ZERMELO_CORE_CLOSED_FORM}
  ${ZERMELO_CORE_SEARCH}
  ${ZERMELO_CORE_THEORY}
  ${ZERMELO_CORE_VALUE}
  ${ZERMELO_CORE_FLIGHTS})
add_library(zermelo::core ALIAS zermelo_core)
# Public headers by part (#include "zermelo/search/solver.hpp"); private ones by part from src/
# (#include "search/front_search.hpp").
target_include_directories(zermelo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(zermelo_core SYSTEM PRIVATE ${ECCODES_INCLUDE_DIR})
target_link_libraries(zermelo_core
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE muparser::muparser PkgConfig::NETCDF ${ECCODES_LIBRARY} zermelo_warnings)
target_compile_definitions(zermelo_core PUBLIC ZERMELO_VERSION="${PROJECT_VERSION}")
