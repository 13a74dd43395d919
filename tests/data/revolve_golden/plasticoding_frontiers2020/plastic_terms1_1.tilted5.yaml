id: robot_2024
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    0:
      id: 1s0
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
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
          id: '3'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '4'
              type: FixedBrick
              orientation: 270
              params:
                blue: 1
                green: 0
                red: 0
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                3:
                  id: 4s3
                  type: TouchSensor
                  orientation: 0
                  params:
                    blue: 0.7
                    green: 0.7
                    red: 0.7
    2:
      id: 1s2
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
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
      layer: input
      part_id: 1s2
      type: Input
    node2:
      id: node2
      layer: input
      part_id: 1s3
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '2'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 1s0
      type: Input
    node5:
      id: node5
      layer: output
      part_id: '3'
      type: Oscillator
    node6:
      id: node6
      layer: input
      part_id: 4s3
      type: Input
    node7:
      id: node7
      layer: output
      part_id: '5'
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
  - dst: node3
    src: node1
    weight: 0.24342642087115496
  - dst: node3
    src: node2
    weight: -0.11555843545353728
  - dst: node3
    src: node4
    weight: 0.45122327727487743
  - dst: node3
    src: node3
    weight: -0.6475894877662722
  - dst: node5
    src: node4
    weight: -0.11555843545353728
  - dst: node5
    src: node5
    weight: -0.6475894877662722
  - dst: node3
    src: node6
    weight: -0.755776148888585
  - dst: node7
    src: node6
    weight: -0.11555843545353728
  params:
    node3:
      amplitude: 1
      period: 3.4299435924885664
      phase_offset: 7.656645682415501
    node5:
      amplitude: 1
      period: 3.4299435924885664
      phase_offset: 6.042959346419348
    node7:
      amplitude: 1.1239026086604014
      period: 3.4299435924885664
      phase_offset: 6.042959346419348
