# tests/data/cli/short_video.yaml at the abstract tier: the video block
# cannot be filmed without bodies, so the run goes on without it.
name: abstract_video
seed: 5
tier: abstract
control_steps: 250
arena:
  outline: [[0, 0], [3.125, 0], [4.125, 0.6], [4.125, 1.0], [3.125, 1.6], [0, 1.6]]
zones:
  - {name: source, role: source, ground: 0.0, stripe: [0, 0.25]}
  - {name: exchange, role: exchange, ground: 0.5, stripe: [2.875, 3.375]}
  - {name: nest, role: nest, ground: 0.25, stripe: [3.875, 4.125]}
lights:
  - {position: [4.125, 0.8, 0.3]}
robots:
  - group: sbots
    model: sbot
    count: 6
    placement: {stripe: [0, 3.125]}
    controller: {name: harvester_storer}
outputs:
  video: {file: clip.mp4, width: 320, height: 240, fps: 10, speed: 5}
