id: robot_2013
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    1:
      id: '2'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
      children:
        1:
          id: '4'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '5'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '6'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
    2:
      id: '3'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
    3:
      id: 1s3
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: input
      part_id: 1s3
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '3'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '4'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '5'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '6'
      type: Oscillator
    node-core1:
      id: node-core1
      layer: input
      part_id: '1'
      type: Input
    node-core2:
      id: node-core2
      layer: input
      part_id: '1'
      type: Input
    node-core3:
      id: node-core3
      layer: input
      part_id: '1'
      type: Input
    node-core4:
      id: node-core4
      layer: input
      part_id: '1'
      type: Input
    node-core5:
      id: node-core5
      layer: input
      part_id: '1'
      type: Input
    node-core6:
      id: node-core6
      layer: input
      part_id: '1'
      type: Input
  connections:
  - dst: node1
    src: node2
    weight: -0.5901209571810677
  - dst: node3
    src: node2
    weight: -0.345195009481794
  - dst: node4
    src: node2
    weight: -0.500185949017925
  - dst: node5
    src: node2
    weight: 0.8657358785263252
  - dst: node6
    src: node2
    weight: 0.8657358785263252
  params:
    node1:
      amplitude: 2.732264750839032
      period: 6.0503929611213065
      phase_offset: 1
    node3:
      amplitude: 3.255507449743643
      period: 6.03586264321747
      phase_offset: 8.298460496014028
    node4:
      amplitude: 1.4001318523067683
      period: 6.0503929611213065
      phase_offset: 1.5565100043743416
    node5:
      amplitude: 2.7843203970579293
      period: 9.37395653382465
      phase_offset: 5.754020682700272
    node6:
      amplitude: 2.7843203970579293
      period: 9.37395653382465
      phase_offset: 5.754020682700272
