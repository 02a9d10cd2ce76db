# The layers of kneewalk and what each may include. Data flows one way:
#
#   geometry <- model <- sim <- analysis <- study <- compute (the figures' compute stage) <- app
#   geometry <- io <- study;   model <- spec <- compute, report, render/draw
#   geometry, io <- plot <- video, render/draw (renderers read datasets; no sim, no analysis)
#
# A library sees only the layers named for it: its include root (build/include-roots/<target>)
# holds links to those layers' directories and nothing else of ours, so an #include of another
# layer fails to compile, and the library links only those layers.

set(KW_LAYER_geometry src/geometry)
set(KW_LAYER_model    src/model)
set(KW_LAYER_sim      src/sim)
set(KW_LAYER_analysis src/analysis)
set(KW_LAYER_io       src/io)
set(KW_LAYER_spec     src/spec)
set(KW_LAYER_study    src/study)
set(KW_LAYER_compute  src/compute)
set(KW_LAYER_report   src/report)
set(KW_LAYER_plot     render/plot)
set(KW_LAYER_video    render/video)
set(KW_LAYER_draw render/draw)

# kw_sees(<target> <layer>...): <target> may include the headers of these layers, as
# "<dir name>/<header>", and of no other layer of ours.
function(kw_sees target)
  set(root ${CMAKE_BINARY_DIR}/include-roots/${target})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root})
  foreach(layer ${ARGN})
    if(NOT DEFINED KW_LAYER_${layer})
      message(FATAL_ERROR "kw_sees(${target}): no layer named '${layer}'")
    endif()
    get_filename_component(name ${KW_LAYER_${layer}} NAME)
    if(EXISTS ${root}/${name})
      message(FATAL_ERROR "kw_sees(${target}): two layers are included as \"${name}/\"")
    endif()
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${KW_LAYER_${layer}} ${root}/${name} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PRIVATE ${root})
endfunction()

# kw_layer(<layer> [SEES <layer>...] [LINKS <target>...]): the static library kneewalk_<layer>
# from the layer directory's sources. It sees itself and the layers named (list every layer whose
# headers its headers include: the list is the layer's whole view), and links their libraries.
function(kw_layer layer)
  cmake_parse_arguments(KW "" "" "SEES;LINKS;SOURCES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${KW_LAYER_${layer}}/*.cpp)
  list(APPEND sources ${KW_SOURCES})
  if(sources)
    add_library(kneewalk_${layer} STATIC ${sources})
    kw_sees(kneewalk_${layer} ${layer} ${KW_SEES})
    foreach(dep ${KW_SEES})
      if(TARGET kneewalk_${dep})
        target_link_libraries(kneewalk_${layer} PRIVATE kneewalk_${dep})
      endif()
    endforeach()
    target_link_libraries(kneewalk_${layer} PUBLIC ${KW_LINKS})
  else()
    add_library(kneewalk_${layer} INTERFACE)
  endif()
endfunction()

# Tests, benchmarks and the front ends above every layer see all of them the classic way.
set(KW_ALL_INCLUDES ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/render)
