---
# Revolve2's babyb_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:271),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 21 modules: 10 active hinges, 10 bricks.
id: babyb_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge10  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick10  # revolve2: core_v1.back.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
    1:  # revolve2 front
      id: Hinge7  # revolve2: core_v1.front
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick7  # revolve2: core_v1.front.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge8  # revolve2: core_v1.front.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Brick8  # revolve2: core_v1.front.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 front
                      id: Hinge9  # revolve2: core_v1.front.attachment.front.attachment.front
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 90
                      children:
                        1:  # revolve2 attachment
                          id: Brick9  # revolve2: core_v1.front.attachment.front.attachment.front.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
    2:  # revolve2 right
      id: Hinge4  # revolve2: core_v1.right
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick4  # revolve2: core_v1.right.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge5  # revolve2: core_v1.right.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 attachment
                  id: Brick5  # revolve2: core_v1.right.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 front
                      id: Hinge6  # revolve2: core_v1.right.attachment.front.attachment.front
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 90
                      children:
                        1:  # revolve2 attachment
                          id: Brick6  # revolve2: core_v1.right.attachment.front.attachment.front.attachment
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
                  children:
                    1:  # revolve2 front
                      id: Hinge3  # revolve2: core_v1.left.attachment.front.attachment.front
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 90
                      children:
                        1:  # revolve2 attachment
                          id: Brick3  # revolve2: core_v1.left.attachment.front.attachment.front.attachment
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
    # 22 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('babyb'), 33]), the best of 64 seeds (SOURCES.md)
    weights: [0.126265, 0.778298, 0.446814, 0.498089, 0.739426, 0.020235, 0.001639, 0.795885, 0.225733, 0.730619, 0.444809, 0.80036, 0.137602, 0.00012, 0.957616, 0.504988, 0.509045, 0.661122, 0.307886, 0.133399, 0.301585, 0.350285]
