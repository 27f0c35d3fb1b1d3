// Assessment for Python: Fitts' law, LWSS path scores, Gaussian-process regression.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "phri/assess/fitts_law.hpp"
#include "phri/assess/lwss.hpp"
#include "phri/gauss/gp_regression.hpp"
#include "phri_bindings.hpp"

namespace bindings {

void BindAssess(py::module_& m) {
  m.def("index_of_difficulty", &phri::IndexOfDifficulty, py::arg("distance"), py::arg("width"), "Fitts' index of difficulty, bits.");
  m.def(
      "fit_fitts_law",
      [](const Eigen::VectorXd& id, const Eigen::VectorXd& mt) {
        const phri::FittsFit f = phri::FitFittsLaw(id, mt);
        return py::dict(py::arg("a") = f.a, py::arg("b") = f.b, py::arg("r2") = f.r2, py::arg("p_slope") = f.p_slope, py::arg("stderr_b") = f.stderr_b,
                        py::arg("n") = f.n);
      },
      py::arg("index_of_difficulty"), py::arg("movement_time"), "Least-squares MT = a + b·ID, with r², the slope's p and standard error.");
  m.def(
      "lwss",
      [](const Eigen::MatrixXd& w, const Eigen::MatrixXd& z, bool z_normalise) {
        phri::LwssOptions o;
        o.z_normalise = z_normalise;
        const phri::LwssScore s = phri::Lwss(w, z, o);
        return py::dict(py::arg("lwss") = s.lwss, py::arg("rmse") = s.rmse, py::arg("dtw_distance") = s.dtw_distance, py::arg("longest_run") = s.longest_run);
      },
      py::arg("path"), py::arg("model"), py::arg("z_normalise") = true,
      "LWSS of a path (samples × DoF) against a model path, with its RMSE and DTW distance (phri-assess lwss; z_normalise=False: --raw).");
  m.def(
      "rmse_lwss_buffer",
      [](const std::vector<Eigen::MatrixXd>& buffer, const Eigen::MatrixXd& model, bool z_normalise) {
        phri::LwssOptions o;
        o.z_normalise = z_normalise;
        return phri::RmseLwssBuffer(buffer, model, o);
      },
      py::arg("buffer"), py::arg("model"), py::arg("z_normalise") = true, "The buffer score g(W, c) of several paths against one model.");

  py::class_<phri::SeKernel>(m, "SeKernel", "Squared-exponential kernel: σ_f² exp(−|a − b|² / 2ℓ²), with noise σ_n².")
      .def(py::init([](double s, double l, double n) { return phri::SeKernel{s, l, n}; }), py::arg("signal_variance") = 1.0, py::arg("length_scale") = 1.0,
           py::arg("noise_variance") = 0.1)
      .def_readwrite("signal_variance", &phri::SeKernel::signal_variance)
      .def_readwrite("length_scale", &phri::SeKernel::length_scale)
      .def_readwrite("noise_variance", &phri::SeKernel::noise_variance);
  py::class_<phri::GaussianProcess>(m, "GaussianProcess", "GP regression with an SE kernel (X: samples × inputs, y: samples).")
      .def(py::init<const Eigen::Ref<const Eigen::MatrixXd>&, const Eigen::Ref<const Eigen::VectorXd>&, const phri::SeKernel&>(), py::arg("X"),
           py::arg("y"), py::arg("kernel"))
      .def_property_readonly("kernel", &phri::GaussianProcess::kernel)
      .def_property_readonly("log_marginal_likelihood", &phri::GaussianProcess::log_marginal_likelihood)
      .def(
          "predict", [](const phri::GaussianProcess& gp, const Eigen::MatrixXd& Xs) {
            const phri::GpPrediction p = gp.Predict(Xs);
            return py::make_tuple(p.mean, p.variance);
          },
          py::arg("Xs"), "Mean and latent variance at the rows of Xs (add the kernel's noise variance for y).");
  m.def(
      "fit_gaussian_process",
      [](const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const phri::SeKernel& start, int restarts) { return phri::FitGaussianProcess(X, y, start, {}, restarts); },
      py::arg("X"), py::arg("y"), py::arg("start") = phri::SeKernel{}, py::arg("restarts") = 5,
      "Hyper-parameters by maximum marginal likelihood (projected BFGS from `start` and `restarts` seeded starts).");
}

}  // namespace bindings
