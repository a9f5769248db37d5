# The bundled sample: a planar ground-robot recording with known truth, made by obscal_simulate at
# build time (small, deterministic for its seed), that scripts/demo.sh calibrates. Planar motion
# leaves the lever arm's height unobservable, so the sample shows an untrusted parameter.
set(OBSCAL_SAMPLE_DIR ${CMAKE_BINARY_DIR}/samples/planar)
add_custom_command(
  OUTPUT ${OBSCAL_SAMPLE_DIR}/simulation.bag ${OBSCAL_SAMPLE_DIR}/truth.yaml
  COMMAND ${CMAKE_COMMAND} -E make_directory ${OBSCAL_SAMPLE_DIR}
  COMMAND $<TARGET_FILE:obscal_simulate> --motion planar --duration 60 --seed 7
          --extrinsic "0.25 -0.1 0.4 0 0 0.3826834 0.9238795" --time-offset 0.035
          -o ${OBSCAL_SAMPLE_DIR} --write-bag --write-truth --write-tum
  DEPENDS obscal_simulate
  COMMENT "Simulating the bundled sample recording (planar driving, known truth)")
add_custom_target(obscal_sample_data ALL DEPENDS ${OBSCAL_SAMPLE_DIR}/simulation.bag)
