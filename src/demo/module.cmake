# demo: demonstrations (validated pose sequences), curve fits, key-pose ranking.
dp_module(demo
  DEPENDS core
  SOURCES demo.cpp ranking.cpp curve_fit_inputs.cpp curve_fit_polynomial.cpp curve_fit_spline.cpp)
