#include "core/engine/modal.hpp"

#include "core/control/lti.hpp"

#include <QCoreApplication>

#include <algorithm>

namespace posicast::engine {

Eigen::MatrixXd closedLoopStateMatrix(const RigConfig& rig)
{
    if (rig.kind == RigKind::Arm)
        return rig::FlexibleArm(rig.arm).linearModel().a;

    // Pendulum linearised at rest: M q'' + C q' + K q = b F, y = x; u = G (r - y), r = 0.
    const rig::PendulumLinearModel p = rig::Pendulum(rig.pendulum).linearModel();
    const Eigen::Matrix3d minv = p.mass.inverse();
    Eigen::MatrixXd ap = Eigen::MatrixXd::Zero(6, 6);
    ap.topRightCorner(3, 3).setIdentity();
    ap.bottomLeftCorner(3, 3) = -minv * p.stiffness;
    ap.bottomRightCorner(3, 3) = -minv * p.damping;
    Eigen::VectorXd bp = Eigen::VectorXd::Zero(6);
    bp.tail(3) = minv * p.input;
    Eigen::RowVectorXd cp = Eigen::RowVectorXd::Zero(6);
    cp(0) = 1.0;

    const control::StateSpace g = control::toStateSpace(rig.controller);
    const Eigen::Index n = g.A.rows();
    Eigen::MatrixXd a(6 + n, 6 + n);
    a.topLeftCorner(6, 6) = ap - bp * g.D(0, 0) * cp;
    a.topRightCorner(6, n) = bp * g.C;
    a.bottomLeftCorner(n, 6) = -g.B * cp;
    a.bottomRightCorner(n, n) = g.A;
    return a;
}

std::vector<control::Mode> closedLoopModes(const RigConfig& rig)
{
    std::vector<control::Mode> modes = control::underdampedModes(closedLoopStateMatrix(rig));
    // A mode without damping comes out of the eigen solver with zeta = +-1e-10 or so; RigConfig::validate()
    // refuses anything really unstable, so what is left below zero is that rounding.
    for (control::Mode& m : modes)
        m.damping = std::max(m.damping, 0.0);
    return modes;
}

std::vector<control::Mode> paperModes(RigKind kind)
{
    if (kind == RigKind::Pendulum)   // seed 001, "Input shaper design"
        return {{2.83, 0.0935}, {6.82, 0.215}, {17.1, 0.0813}};
    return {};
}

std::vector<control::Mode> designModes(const RigConfig& rig, const ShaperSettings& settings)
{
    std::vector<control::Mode> modes = settings.modes == ModeSource::Custom ? settings.customModes
                                       : settings.modes == ModeSource::Paper ? paperModes(rig.kind)
                                                                              : closedLoopModes(rig);
    if (modes.empty())
        throw ConfigError(QCoreApplication::translate("posicast::engine",
                                                      "%1: shaper.modes: the seed gives no modes for this rig; use \"model\" or a list")
                              .arg(rig.source).toStdString());
    if (settings.modeCount > 0 && settings.modeCount < modes.size())
        modes.resize(settings.modeCount);
    if (modes.size() > kMaxShaperModes)
        modes.resize(kMaxShaperModes);
    return modes;
}

} // namespace posicast::engine
