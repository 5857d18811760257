// Eigen: fixed and dynamic matrices, decompositions, geometry (the flight code's library).
// No trigonometry (AngleAxis, slerp): qemu-ppc could not run it (FACTS.md section 7).
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cstdio>

int main() {
  Eigen::Matrix3d r = Eigen::Quaterniond(0.9, 0.1, 0.3, -0.2).normalized().toRotationMatrix();
  const Eigen::Vector3d p(1.0, -2.0, 0.5);
  const Eigen::Vector3d q = r * p;
  std::printf("rotated %.15g %.15g %.15g det %.15g\n", q.x(), q.y(), q.z(), r.determinant());
  Eigen::MatrixXd a(12, 12);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) a(i, j) = 1.0 / (i + j + 1) + (i == j ? 2.0 : 0.0);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(12, -1.0, 1.0);
  const Eigen::VectorXd x = a.partialPivLu().solve(b);
  const Eigen::VectorXd y = a.llt().solve(b);
  std::printf("lu residual %.3e llt-lu %.3e x0 %.15g x11 %.15g\n", (a * x - b).norm(),
              (x - y).norm(), x(0), x(11));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
  std::printf("eigen min %.12g max %.12g\n", eig.eigenvalues()(0), eig.eigenvalues()(11));
  Eigen::Matrix<double, 20, 3> pts;
  for (int i = 0; i < 20; ++i) pts.row(i) << i * 0.1, (i % 5) * 0.2, 0.01 * i * i;
  const Eigen::RowVector3d mean = pts.colwise().mean();
  const Eigen::Matrix3d cov = (pts.rowwise() - mean).transpose() * (pts.rowwise() - mean) / 19.0;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU);
  std::printf("plane normal %.10f %.10f %.10f sv %.10g\n", std::abs(svd.matrixU()(0, 2)),
              std::abs(svd.matrixU()(1, 2)), std::abs(svd.matrixU()(2, 2)),
              svd.singularValues()(2));
  const Eigen::Quaterniond qa = Eigen::Quaterniond(0.8, 0.0, 0.0, 0.6).normalized();
  const Eigen::Quaterniond qb = Eigen::Quaterniond(0.7, -0.7, 0.1, 0.0).normalized();
  const Eigen::Quaterniond qs = (qa * qb.conjugate()).normalized();
  std::printf("product %.12f %.12f %.12f %.12f\n", qs.w(), qs.x(), qs.y(), qs.z());
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity() * 0.5f;
  m(0, 3) = 3.0f;
  std::printf("float inverse %.7g %.7g\n", m.inverse()(0, 3), m.inverse()(1, 1));
  return 0;
}
