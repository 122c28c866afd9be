# Runs every GLB Relievo writes through the Khronos glTF-Validator (tools/gltf/validate.js): the export
# samples, and — when the relievo tool is built — `relievo generate` on the bundled default model with
# every export option and the engraving of `relievo lineart --relief --solid`. Fails on any error or
# warning, and when node or the validator package is missing (tools/setup installs both).
#   -DSAMPLES=<write_gltf_samples> -DRELIEVO=<relievo or empty> -DMODEL=<model file> -DNODE=<node>
#   -DVALIDATE=<tools/gltf/validate.js> -DOUT=<scratch folder>
if(NOT NODE)
  message(FATAL_ERROR "node (Node.js) was not found when configuring; run tools/setup")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

execute_process(COMMAND "${SAMPLES}" "${OUT}/samples" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "write_gltf_samples failed (${rc})")
endif()

if(RELIEVO)
  if(NOT EXISTS "${MODEL}")
    message(STATUS "bundled model ${MODEL} is missing: generating from the sample model instead")
    set(MODEL "${OUT}/samples/model.obj")
  endif()
  foreach(style oil clay)
    execute_process(COMMAND "${RELIEVO}" generate "${MODEL}" -o "${OUT}/${style}" --style ${style} --size 256
                            --split-groups --maps --solid --width-mm 120 --quiet
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "relievo generate --style ${style} failed (${rc})")
    endif()
  endforeach()
  # The engraved relief of the line art and its print solid.
  execute_process(COMMAND "${RELIEVO}" lineart "${MODEL}" -o "${OUT}/lineart" --size 256 --relief --solid
                          --width-mm 120 --quiet
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "relievo lineart --relief --solid failed (${rc})")
  endif()
endif()

file(GLOB_RECURSE files "${OUT}/*.glb")
list(SORT files)
list(LENGTH files count)
if(count EQUAL 0)
  message(FATAL_ERROR "no .glb files were written")
endif()
execute_process(COMMAND "${NODE}" "${VALIDATE}" ${files} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "glTF-Validator reported errors or warnings (or could not run: ${rc})")
endif()
message(STATUS "${count} GLB files pass the glTF-Validator")
