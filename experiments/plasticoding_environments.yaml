# Plastic plasticoding evolved in two environments at once (the plasticoding paper's setting,
# Revolve tag paper/frontiers2020_plasticoding): every individual is developed and evaluated on
# the plane and on the 5° slope, and selected on the front of its two fitnesses (total_slaves:
# how many of the pool it beats in both). Tiny sizes: seconds on two cores.
# `revolve evolve experiments/plasticoding_environments.yaml`
name: plasticoding_environments
seed: 1
genotype: plasticoding
genotype_config:
  plastic: true
  i_iterations: 2
  max_structural_modules: 15
population:
  size: 6
  offspring: 3
  generations: 4
simulation:
  environments:
    plane: {world: worlds/plane.world, z_start: 0.03}
    tilted5: {world: worlds/tilted5.world, z_start: 0.1}
  front: total_slaves
  model_path: [models]
  evaluation_time: 8
  grace_time: 1
  fitness: displacement_velocity
evaluator:
  type: process
