// Mirror images across a plane wall (sdph_mirror.h): position, velocity and stress of the
// image against the reflection R = I - 2 n n^T written out.
#include "sdph_mirror.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// R A R for the symmetric tensor of packed components (2-D xx yy xy; 3-D xx yy zz xy xz yz)
void reflect_tensor(int dim, int axis, const double *packed, double *out)
{
  double a[3][3] = {};
  if (dim == 2) {
    a[0][0] = packed[0], a[1][1] = packed[1], a[0][1] = a[1][0] = packed[2];
  } else {
    a[0][0] = packed[0], a[1][1] = packed[1], a[2][2] = packed[2];
    a[0][1] = a[1][0] = packed[3], a[0][2] = a[2][0] = packed[4], a[1][2] = a[2][1] = packed[5];
  }
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, ra[3][3] = {}, rar[3][3] = {};
  r[axis][axis] = -1.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++) ra[i][j] += r[i][k] * a[k][j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++) rar[i][j] += ra[i][k] * r[k][j];
  if (dim == 2) {
    out[0] = rar[0][0], out[1] = rar[1][1], out[2] = rar[0][1];
  } else {
    out[0] = rar[0][0], out[1] = rar[1][1], out[2] = rar[2][2];
    out[3] = rar[0][1], out[4] = rar[0][2], out[5] = rar[1][2];
  }
}

}    // namespace

TEST(Mirror, PositionIsReflectedAcrossThePlane)
{
  int checked = 0;
  for (int axis = 0; axis < 3; axis++)
    for (int side : {1, -1}) {
      sdph::MirrorPlane p;
      p.axis = axis;
      p.position = 0.3;
      p.side = side;
      double x[3] = {0.1, 0.2, 0.4};
      x[axis] = 0.3 + side * 0.05;    // on the bed's side, 0.05 from the plane
      double image[3], back[3];
      sdph::mirror_position<3>(p, x, image);
      sdph::mirror_position<3>(p, image, back);
      EXPECT_NEAR(p.distance(x), 0.05, 1e-15);
      EXPECT_NEAR(p.distance(image), -0.05, 1e-15) << "the image lies beyond the wall";
      for (int a = 0; a < 3; a++) {
        EXPECT_DOUBLE_EQ(back[a], x[a]);
        if (a != axis) { EXPECT_EQ(image[a], x[a]); }
      }
      checked++;
    }
  EXPECT_EQ(checked, 6);
}

TEST(Mirror, VelocityIsReflectedForFreeSlipAndReversedForNoSlip)
{
  const double v[3] = {0.3, -0.7, 1.1};
  int checked = 0;
  for (int axis = 0; axis < 3; axis++) {
    sdph::MirrorPlane p;
    p.axis = axis;
    double image[3];
    p.noslip = false;
    sdph::mirror_velocity<3>(p, v, image);
    for (int a = 0; a < 3; a++) EXPECT_EQ(image[a], a == axis ? -v[a] : v[a]);
    // the mean of particle and image on the wall: tangential v kept, no normal flow through it
    p.noslip = true;
    sdph::mirror_velocity<3>(p, v, image);
    for (int a = 0; a < 3; a++) EXPECT_EQ(image[a] + v[a], 0.0) << "no slip: zero on the wall";
    checked++;
  }
  EXPECT_EQ(checked, 3);
}

TEST(Mirror, StressIsReflectedLikeATensor)
{
  const double s3[6] = {-1.5, -2.5, -3.5, 0.4, -0.6, 0.8}, s2[3] = {-1.5, -2.5, 0.4};
  int checked = 0;
  for (int axis = 0; axis < 3; axis++) {
    sdph::MirrorPlane p;
    p.axis = axis;
    double image[6], expected[6];
    sdph::mirror_stress<3>(p, s3, image);
    reflect_tensor(3, axis, s3, expected);
    for (int k = 0; k < 6; k++) EXPECT_EQ(image[k], expected[k]) << "axis " << axis << " k " << k;
    if (axis < 2) {
      sdph::mirror_stress<2>(p, s2, image);
      reflect_tensor(2, axis, s2, expected);
      for (int k = 0; k < 3; k++) EXPECT_EQ(image[k], expected[k]) << "2-D axis " << axis;
    }
    checked++;
  }
  EXPECT_EQ(checked, 3);
}
