# Revolve's L-system (plasticoding) genotype: grammars that develop into bodies with
# oscillator neural networks. `revolve evolve experiments/plasticoding.yaml`
name: plasticoding
seed: 1
genotype: plasticoding
genotype_config:
  e_max_groups: 3
  i_iterations: 3
  max_structural_modules: 30
population:
  size: 20
  offspring: 10
  generations: 20
  management: steady_state
  crossover_probability: 0.8
  mutation_probability: 0.8
simulation:
  world: worlds/plane.world
  model_path: [models]
  evaluation_time: 20
  grace_time: 1
  fitness: displacement_velocity
evaluator:
  type: process
