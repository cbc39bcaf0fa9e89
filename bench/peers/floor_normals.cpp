// The floor for normal estimation: plain nanoflann k-nearest-neighbour queries (k = 20, the
// point itself included, as PCL and Open3D count it) and a PCA normal per point (smallest
// eigenvector of the 3x3 covariance, Eigen::SelfAdjointEigenSolver), in parallel with OpenMP.
// No tie-breaking, no rings, no orientation: the least any k = 20 normal estimator does.
//   floor_normals CLOUD [--k K] [--threads T]
// Reads the cloud with sharplines' reader (not timed), then prints on stdout one line:
//   seconds S points N   (S: tree build + all queries + all normals, wall time)
#include "sharplines/io.hpp"

#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <vector>

namespace {

struct Adaptor {
  const std::vector<Eigen::Vector3f>* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*pts)[i][static_cast<int>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>, Adaptor, 3, std::size_t>;

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: floor_normals CLOUD [--k K] [--threads T]\n");
    return 2;
  }
  int k = 20;
  for (int a = 2; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--k")) k = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--threads")) omp_set_num_threads(std::atoi(argv[a + 1]));
  }
  try {
    const sharplines::PointCloud cloud = sharplines::read_points(argv[1]);
    // Float coordinates centred on the bounding box, as the pipeline works (not timed).
    Eigen::Vector3d lo = cloud.points.front(), hi = lo;
    for (const auto& p : cloud.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector3d c = 0.5 * (lo + hi);
    std::vector<Eigen::Vector3f> pts(cloud.size());
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = (cloud.points[i] - c).cast<float>();
    const std::size_t n = pts.size();
    const std::size_t kk = std::min<std::size_t>(static_cast<std::size_t>(k), n);
    std::vector<Eigen::Vector3f> normals(n);

    const auto t0 = std::chrono::steady_clock::now();
    Adaptor adaptor{&pts};
    Tree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree.buildIndex();
#pragma omp parallel
    {
      std::vector<std::size_t> idx(kk);
      std::vector<float> d2(kk);
#pragma omp for schedule(static)
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
        const std::size_t found = tree.knnSearch(pts[i].data(), kk, idx.data(), d2.data());
        Eigen::Vector3f mean = Eigen::Vector3f::Zero();
        for (std::size_t j = 0; j < found; ++j) mean += pts[idx[j]];
        mean /= static_cast<float>(found);
        Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
        for (std::size_t j = 0; j < found; ++j) {
          const Eigen::Vector3f d = pts[idx[j]] - mean;
          cov.noalias() += d * d.transpose();
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
        normals[i] = eig.eigenvectors().col(0);
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double check = 0;  // keeps the normals observable
    for (const auto& v : normals) check += std::abs(v.z());
    std::printf("seconds %.6f points %zu check %.3f\n", s, n, check / static_cast<double>(n));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "floor_normals: %s\n", e.what());
    return 1;
  }
  return 0;
}
