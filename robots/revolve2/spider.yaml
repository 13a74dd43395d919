---
# Revolve2's spider_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:40),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 17 modules: 8 active hinges, 8 bricks.
id: spider_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge7  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick7  # revolve2: core_v1.back.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge8  # revolve2: core_v1.back.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Brick8  # revolve2: core_v1.back.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
    1:  # revolve2 front
      id: Hinge5  # revolve2: core_v1.front
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick5  # revolve2: core_v1.front.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge6  # revolve2: core_v1.front.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Brick6  # revolve2: core_v1.front.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
    2:  # revolve2 right
      id: Hinge3  # revolve2: core_v1.right
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick3  # revolve2: core_v1.right.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge4  # revolve2: core_v1.right.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Brick4  # revolve2: core_v1.right.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
    3:  # revolve2 left
      id: Hinge1  # revolve2: core_v1.left
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick1  # revolve2: core_v1.left.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge2  # revolve2: core_v1.left.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Brick2  # revolve2: core_v1.left.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
brain:
  type: cpg
  learner:
    type: none
  controller:
    reset_neuron_random: false
    use_frame_of_reference: false
    init_neuron_state: 0.707
    range_ub: 1.0
    signal_factor_all: 4.0
    signal_factor_mid: 2.5
    signal_factor_left_right: 2.5
    abs_output_bound: 1.0
    # 18 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('spider'), 20]), the best of 64 seeds (SOURCES.md)
    weights: [0.290101, 0.481029, 0.175401, 0.036247, 0.543176, 0.645018, 0.651918, 0.240381, 0.62944, 0.717282, 0.174188, 0.734164, 0.34053, 0.671744, 0.496833, 0.854786, 0.70045, 0.997915]
