// Peer: PCL's pcl::NormalEstimationOMP with k = 20 (the point itself included), on all cores.
//   pcl_normals CLOUD [--k K] [--threads T]
// Reads the cloud with sharplines' reader into a pcl::PointCloud<pcl::PointXYZ> (not
// timed), then times only the normal estimation: the k-d tree build and compute(). Prints:
//   seconds S points N
// Built by bench/CMakeLists.txt only when PCL (Debian libpcl-dev) is found.
#include "sharplines/io.hpp"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: pcl_normals CLOUD [--k K] [--threads T]\n");
    return 2;
  }
  int k = 20;
  unsigned threads = 0;  // 0: PCL's automatic choice (all cores)
  for (int a = 2; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--k")) k = std::atoi(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--threads")) threads = static_cast<unsigned>(std::atoi(argv[a + 1]));
  }
  try {
    const sharplines::PointCloud in = sharplines::read_points(argv[1]);
    // Centred on the bounding box before the cast to float, as sharplines works (not timed).
    Eigen::Vector3d lo = in.points.front(), hi = lo;
    for (const auto& p : in.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const Eigen::Vector3d c = 0.5 * (lo + hi);
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Eigen::Vector3f p = (in.points[i] - c).cast<float>();
      (*cloud)[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
    }
    pcl::PointCloud<pcl::Normal> normals;

    const auto t0 = std::chrono::steady_clock::now();
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(threads);
    ne.setInputCloud(cloud);
    ne.setSearchMethod(tree);  // the tree is built here (setInputCloud inside initCompute)
    ne.setKSearch(k);
    ne.compute(normals);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    double check = 0;  // keeps the normals observable
    for (const auto& nrm : normals) check += std::isfinite(nrm.normal_z) ? std::abs(nrm.normal_z) : 0.0;
    std::printf("seconds %.6f points %zu check %.3f\n", s, normals.size(), check / static_cast<double>(normals.size()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcl_normals: %s\n", e.what());
    return 1;
  }
  return 0;
}
