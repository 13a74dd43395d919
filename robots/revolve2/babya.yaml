---
# Revolve2's babya_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:97),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 16 modules: 8 active hinges, 7 bricks.
id: babya_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge5  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Brick4  # revolve2: core_v1.back.attachment
          type: FixedBrick
          params: {red: 0.1961, green: 0.1961, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 front
              id: Hinge6  # revolve2: core_v1.back.attachment.front
              type: ActiveHinge
              params: {red: 1.0, green: 1.0, blue: 1.0}
              orientation: 90
              children:
                1:  # revolve2 attachment
                  id: Brick5  # revolve2: core_v1.back.attachment.front.attachment
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: -90
                  children:
                    2:  # revolve2 right
                      id: Hinge8  # revolve2: core_v1.back.attachment.front.attachment.right
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick7  # revolve2: core_v1.back.attachment.front.attachment.right.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                    3:  # revolve2 left
                      id: Hinge7  # revolve2: core_v1.back.attachment.front.attachment.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick6  # revolve2: core_v1.back.attachment.front.attachment.left.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
    2:  # revolve2 right
      id: Hinge2  # revolve2: core_v1.right
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 0
      children:
        1:  # revolve2 attachment
          id: Hinge3  # revolve2: core_v1.right.attachment
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: 90
          children:
            1:  # revolve2 attachment
              id: Brick2  # revolve2: core_v1.right.attachment.attachment
              type: FixedBrick
              params: {red: 0.1961, green: 0.1961, blue: 1.0}
              orientation: -90
              children:
                1:  # revolve2 front
                  id: Hinge4  # revolve2: core_v1.right.attachment.attachment.front
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 attachment
                      id: Brick3  # revolve2: core_v1.right.attachment.attachment.front.attachment
                      type: FixedBrick
                      params: {red: 0.1961, green: 0.1961, blue: 1.0}
                      orientation: 0
    3:  # revolve2 left
      id: Hinge1  # revolve2: core_v1.left
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 0
      children:
        1:  # revolve2 attachment
          id: Brick1  # revolve2: core_v1.left.attachment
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
    # 16 weights (hinges, then coupled pairs; see SOURCES.md), uniform [0, 1]:
    # numpy default_rng([crc32('babya'), 18]), the best of 64 seeds (SOURCES.md)
    weights: [0.531179, 0.295547, 0.167824, 0.317787, 0.450668, 0.317149, 0.824715, 0.209465, 0.321995, 0.334973, 0.006894, 0.638767, 0.640313, 0.984956, 0.863652, 0.647643]
