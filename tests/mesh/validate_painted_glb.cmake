# Paints the bundled models to GLB with `relievo paint` and runs the Khronos glTF-Validator
# (tools/gltf/validate.js) on them: 0 errors and 0 warnings required. Reports "validator skipped" (which the
# test's SKIP_REGULAR_EXPRESSION turns into a skip) when Node.js or the validator package is missing
# (tools/setup installs both).
#   -DRELIEVO=<relievo> -DNODE=<node or empty> -DVALIDATE=<tools/gltf/validate.js> -DMODELS=<models/>
#   -DOUT=<scratch folder>
get_filename_component(tools_dir "${VALIDATE}" DIRECTORY)
if(NOT NODE OR NOT EXISTS "${tools_dir}/node_modules/gltf-validator")
  message("validator skipped: Node.js or the gltf-validator package is missing (run tools/setup)")
  return()
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(files)
foreach(model spot teapot)
  execute_process(COMMAND "${RELIEVO}" paint "${MODELS}/${model}.obj" --rules "${MODELS}/${model}.paint.json"
                          -o "${OUT}/${model}.glb" --quiet
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "relievo paint ${model} failed (${rc})")
  endif()
  list(APPEND files "${OUT}/${model}.glb")
endforeach()
execute_process(COMMAND "${NODE}" "${VALIDATE}" ${files} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "glTF-Validator reported errors or warnings on the painted GLB files (${rc})")
endif()
