// OpenCV 4.6 peers of the closed forms, in the same registry so every comparison is side by
// side: opencv_tsai, opencv_park, opencv_horaud, opencv_andreff, opencv_daniilidis
// (cv::calibrateHandEye, AX = XB) and opencv_shah, opencv_li (cv::calibrateRobotWorldHandEye,
// AX = ZB). Frames: calibrateHandEye takes R_gripper2base = T_base_flange and R_target2cam =
// T_camera_target and returns R_cam2gripper = T_flange_camera; calibrateRobotWorldHandEye
// takes R_world2cam = T_camera_target and R_base2gripper = T_base_flange^-1 and returns
// R_base2world = T_base_target^-1 and R_gripper2cam = T_flange_camera^-1. For the AX = XB
// peers T_base_target is averaged as for ours. An OpenCV exception or a non-finite or
// non-rigid answer (OpenCV 4.6's Tsai, Horaud and Daniilidis fail on some pose sets, OpenCV
// issue 24871) is Termination::kFailed. OpenCV headers stay in opencv_peers.cc.
#pragma once

#include "algorithms/handeye/handeye.h"

namespace castbench::handeye {

void AddOpenCvPeers(Registry<Solver>* registry);

}  // namespace castbench::handeye
