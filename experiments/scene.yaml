# Evolution in company: every direct-tree robot is evaluated with two others drawn from the
# population (placed at random without overlap) and Revolve2's ball in front of it. Every
# robot's fitness is stored per robot (table individual_scene). For fixed companions give
# robot files instead: `from: [robots/revolve2/gecko.yaml]`.
# `revolve evolve experiments/scene.yaml` writes output/scene/.
name: scene
seed: 7
genotype: direct_tree
genotype_config:
  min_parts: 5
  max_parts: 12
  init_n_parts_mu: 8
  init_n_parts_sigma: 2
population:
  size: 10
  offspring: 10
  generations: 10
simulation:
  world: worlds/plane.world
  model_path: [models]
  evaluation_time: 20
  grace_time: 1
  fitness: displacement_velocity
  scene:
    companions:
      from: population
      count: 2
      placement: random
      area: 4.0
    objects:
      - {model: ball, pose: [0.6, 0.0, 0.1], radius: 0.1, mass: 0.1}
evaluator:
  type: process
  timeout: 120
