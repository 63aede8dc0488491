# stt-replay: the library (the replay, the lockstep comparison; unit-tested) and the command line.
stt_add_recording_tool(stt_replay stt-replay replay.cpp)
