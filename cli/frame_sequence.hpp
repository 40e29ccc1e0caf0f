#pragma once
// `raystep render --frames K`: a sequence of K images along the path the camera and object
// moves make. Frame k (from 1) has the moves applied k times, so frame 1 is the image the same
// command without --frames renders, and each later frame moves once more: `--turn-right 10
// --frames 36` turns the camera all the way round. Each frame is written to its own file, -o
// with the frame number before the extension: out/anim.png gives out/anim_0001.png, ...
#include <string>

namespace raystep::cli {

constexpr int kMaxFrames = 9999;  // four digits in the names

// The file of frame `frame` (1 to kMaxFrames) of the sequence whose -o is `output`.
std::string frame_path(const std::string& output, int frame);

}  // namespace raystep::cli
