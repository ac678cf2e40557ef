# brittle::kromm — Kromm's elastic cavity solution as first-kind Volterra convolution
# equations (Appendix B): product-integration schemes, direct and FFT-blocked solvers,
# and a branch-cut Laplace-inversion reference.
brittle_add_module(kromm
  SOURCES src/Kernel.cpp src/Schemes.cpp src/VolterraSolver.cpp src/Kromm.cpp src/Reference.cpp src/SceneIO.cpp
  PUBLIC_LIBS brittle::common
  PRIVATE_LIBS GSL::gsl)

brittle_add_executable(brittle-kromm SOURCES app/main.cpp LIBS brittle::kromm brittle::common)
