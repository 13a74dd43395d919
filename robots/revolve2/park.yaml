---
# Revolve2's park_v1 (revolve2-standards 1.2.4, revolve2/standards/modular_robots_v1.py:239),
# generated with Revolve's modules (sizes and masses): see SOURCES.md.
# 15 modules: 8 active hinges, 6 bricks.
id: park_v1
body:
  id: Core  # revolve2: core_v1
  type: Core
  params: {red: 1.0, green: 0.1961, blue: 0.1961}
  children:
    0:  # revolve2 back
      id: Hinge1  # revolve2: core_v1.back
      type: ActiveHinge
      params: {red: 1.0, green: 1.0, blue: 1.0}
      orientation: 90
      children:
        1:  # revolve2 attachment
          id: Hinge2  # revolve2: core_v1.back.attachment
          type: ActiveHinge
          params: {red: 1.0, green: 1.0, blue: 1.0}
          orientation: -90
          children:
            1:  # revolve2 attachment
              id: Brick1  # revolve2: core_v1.back.attachment.attachment
              type: FixedBrick
              params: {red: 0.1961, green: 0.1961, blue: 1.0}
              orientation: 0
              children:
                1:  # revolve2 front
                  id: Brick3  # revolve2: core_v1.back.attachment.attachment.front
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                  children:
                    1:  # revolve2 front
                      id: Hinge5  # revolve2: core_v1.back.attachment.attachment.front.front
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: -90
                    2:  # revolve2 right
                      id: Hinge4  # revolve2: core_v1.back.attachment.attachment.front.right
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: -90
                    3:  # revolve2 left
                      id: Hinge6  # revolve2: core_v1.back.attachment.attachment.front.left
                      type: ActiveHinge
                      params: {red: 1.0, green: 1.0, blue: 1.0}
                      orientation: 0
                      children:
                        1:  # revolve2 attachment
                          id: Brick4  # revolve2: core_v1.back.attachment.attachment.front.left.attachment
                          type: FixedBrick
                          params: {red: 0.1961, green: 0.1961, blue: 1.0}
                          orientation: 0
                          children:
                            1:  # revolve2 front
                              id: Hinge8  # revolve2: core_v1.back.attachment.attachment.front.left.attachment.front
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: 0
                              children:
                                1:  # revolve2 attachment
                                  id: Brick6  # revolve2: core_v1.back.attachment.attachment.front.left.attachment.front.attachment
                                  type: FixedBrick
                                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                                  orientation: 0
                            2:  # revolve2 right
                              id: Hinge7  # revolve2: core_v1.back.attachment.attachment.front.left.attachment.right
                              type: ActiveHinge
                              params: {red: 1.0, green: 1.0, blue: 1.0}
                              orientation: -90
                            3:  # revolve2 left
                              id: Brick5  # revolve2: core_v1.back.attachment.attachment.front.left.attachment.left
                              type: FixedBrick
                              params: {red: 0.1961, green: 0.1961, blue: 1.0}
                              orientation: 0
                2:  # revolve2 right
                  id: Brick2  # revolve2: core_v1.back.attachment.attachment.right
                  type: FixedBrick
                  params: {red: 0.1961, green: 0.1961, blue: 1.0}
                  orientation: 0
                3:  # revolve2 left
                  id: Hinge3  # revolve2: core_v1.back.attachment.attachment.left
                  type: ActiveHinge
                  params: {red: 1.0, green: 1.0, blue: 1.0}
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
    # numpy default_rng([crc32('park'), 45]), the best of 64 seeds (SOURCES.md)
    weights: [0.18902, 0.989096, 0.643816, 0.066861, 0.910434, 0.716106, 0.14372, 0.906141, 0.989576, 0.205207, 0.143262, 0.73522, 0.318059, 0.092356, 0.210931, 0.592654]
