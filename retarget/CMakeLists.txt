mannequin_library(retarget DEPS mannequin::body mannequin::kinematics TBB::tbb)
