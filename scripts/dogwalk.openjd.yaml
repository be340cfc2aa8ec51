# Open Job Description job template (specification jobtemplate-2023-09, with
# the TASK_CHUNKING extension) for rendering a dogwalk script: a Render step
# whose tasks are contiguous chunks of frames, then a Video step that runs
# when every chunk has succeeded. docs/scale-out.md, "Open Job Description",
# says how to submit it and what of it is tested (tests/farm/openjd_test.py).
#
# Frames must be the script's frames, numbered from 0: `dogwalk check SCRIPT`
# prints them (`frames 480 (0-479, ...)` -> Frames=0-479). Script, OutputDir,
# Video, Dogwalk and MakeVideo must be paths the workers see.
specificationVersion: jobtemplate-2023-09
extensions:
  - TASK_CHUNKING
name: dogwalk render
description: >-
  Renders a dogwalk speed script to numbered PNG or EXR frames in chunks,
  then assembles the PNG frames into an H.264 video with make-video.sh.
parameterDefinitions:
  - name: Script
    type: PATH
    objectType: FILE
    dataFlow: IN
    description: The speed script (docs/script-format.md).
  - name: OutputDir
    type: PATH
    objectType: DIRECTORY
    dataFlow: OUT
    description: The folder the frames are written to.
  - name: FramePrefix
    type: STRING
    default: frame
    minLength: 1
    description: Frame files are OutputDir/FramePrefix.0000.png and so on.
  - name: Frames
    type: STRING
    default: "0-479"
    description: The frames to render, numbered from 0; dogwalk check prints the script's.
  - name: ChunkSize
    type: INT
    default: 100
    minValue: 1
    description: >-
      Frames per task. Each task starts one dogwalk process, so chunks of a few
      hundred frames keep the start-up a small share (docs/scale-out.md).
  - name: Size
    type: STRING
    default: 1280x720
    description: Frame size WIDTHxHEIGHT in pixels (overrides the script's size).
  - name: Format
    type: STRING
    default: png
    allowedValues: [png, exr]
    description: png frames also make a video; exr frames do not.
  - name: Threads
    type: INT
    default: 2
    minValue: 1
    maxValue: 1024
    description: Render threads of each task; give it the cores a worker grants a session.
  - name: Fps
    type: STRING
    default: "30"
    description: The script's frame rate, for the video (dogwalk check prints it).
  - name: Video
    type: PATH
    objectType: FILE
    dataFlow: OUT
    description: The video made from the PNG frames (replaced if it exists).
  - name: Dogwalk
    type: STRING
    default: dogwalk
    description: The dogwalk command on the workers.
  - name: MakeVideo
    type: STRING
    default: make-video.sh
    description: dogwalk's scripts/make-video.sh on the workers.
steps:
  - name: Render
    parameterSpace:
      taskParameterDefinitions:
        - name: Frame
          type: CHUNK[INT]
          range: "{{Param.Frames}}"
          chunks:
            defaultTaskCount: "{{Param.ChunkSize}}"
            rangeConstraint: CONTIGUOUS
    script:
      actions:
        onRun:
          command: "{{Param.Dogwalk}}"
          # A chunk arrives as "A-B" (one frame: "A-A"), which --frames takes
          # as it is. --skip-existing keeps the whole frames of an attempt that
          # was cancelled or failed; --progress openjd prints openjd_progress
          # and openjd_status lines on stdout.
          args:
            - render
            - "{{Param.Script}}"
            - --frames
            - "{{Task.Param.Frame}}"
            - --size
            - "{{Param.Size}}"
            - --format
            - "{{Param.Format}}"
            - --threads
            - "{{Param.Threads}}"
            - --skip-existing
            - --progress
            - openjd
            - --output
            - "{{Param.OutputDir}}/{{Param.FramePrefix}}.%04d.{{Param.Format}}"
          # SIGTERM first: dogwalk finishes the frames in flight and exits,
          # leaving no partial frame; SIGKILL only after 30 s.
          cancelation:
            mode: NOTIFY_THEN_TERMINATE
            notifyPeriodInSeconds: 30
  - name: Video
    dependencies:
      - dependsOn: Render
    script:
      actions:
        onRun:
          command: bash
          # Values reach the script as arguments, never pasted into its text,
          # so paths need no shell quoting.
          args:
            - "{{Task.File.MakeVideo}}"
            - "{{Param.Format}}"
            - "{{Param.MakeVideo}}"
            - "{{Param.OutputDir}}"
            - "{{Param.Video}}"
            - "{{Param.Fps}}"
      embeddedFiles:
        - name: MakeVideo
          type: TEXT
          filename: make-video-step.sh
          data: |
            set -euo pipefail
            format=$1 make_video=$2 frames=$3 video=$4 fps=$5
            if [ "$format" != png ]; then
              echo "openjd_status: $format frames: no video (make-video.sh reads PNG frames)"
              exit 0
            fi
            echo "openjd_status: making $video"
            "$make_video" "$frames" "$video" --fps "$fps" --overwrite
            echo "openjd_progress: 100"
            echo "openjd_status: made $video"
