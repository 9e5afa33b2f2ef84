#include "ui/channel_labels.hpp"

#include <QCoreApplication>


namespace posicast::ui {
namespace {

struct KeyText {
    const char* key;
    const char* text;   // English, marked for lupdate
};

constexpr KeyText kChannelLabels[] = {
    // The pipeline's channels (core/engine/pipeline.cpp)
    {"reference", QT_TRANSLATE_NOOP("posicast::ui::channels", "reference")},
    {"shaped_reference", QT_TRANSLATE_NOOP("posicast::ui::channels", "shaped reference")},
    {"desired_acceleration", QT_TRANSLATE_NOOP("posicast::ui::channels", "desired acceleration")},
    {"estimate_a", QT_TRANSLATE_NOOP("posicast::ui::channels", "estimate A")},
    {"estimate_b", QT_TRANSLATE_NOOP("posicast::ui::channels", "estimate B")},
    {"estimated_natural_frequency", QT_TRANSLATE_NOOP("posicast::ui::channels", "estimated natural frequency")},
    {"estimated_damping", QT_TRANSLATE_NOOP("posicast::ui::channels", "estimated damping")},
    {"delay_t", QT_TRANSLATE_NOOP("posicast::ui::channels", "delay T")},
    {"gain_k1", QT_TRANSLATE_NOOP("posicast::ui::channels", "gain K1")},
    // The flexible arm (core/rig/flexible_arm.cpp)
    {"shaft_setpoint", QT_TRANSLATE_NOOP("posicast::ui::channels", "shaft set-point")},
    {"shaft_angle_encoder", QT_TRANSLATE_NOOP("posicast::ui::channels", "shaft angle (encoder)")},
    {"tip_acceleration", QT_TRANSLATE_NOOP("posicast::ui::channels", "tip acceleration (accelerometer)")},
    {"motor_torque", QT_TRANSLATE_NOOP("posicast::ui::channels", "motor torque")},
    {"tip_deflection", QT_TRANSLATE_NOOP("posicast::ui::channels", "tip deflection")},
    {"shaft_angle_true", QT_TRANSLATE_NOOP("posicast::ui::channels", "shaft angle (true)")},
    // The pendulum (core/rig/pendulum.cpp)
    {"push_force", QT_TRANSLATE_NOOP("posicast::ui::channels", "push force")},
    {"slider_position", QT_TRANSLATE_NOOP("posicast::ui::channels", "slider position")},
    {"link1_angle", QT_TRANSLATE_NOOP("posicast::ui::channels", "link 1 angle")},
    {"link2_angle", QT_TRANSLATE_NOOP("posicast::ui::channels", "link 2 angle")},
    {"payload_position", QT_TRANSLATE_NOOP("posicast::ui::channels", "payload position")},
    {"payload_acceleration", QT_TRANSLATE_NOOP("posicast::ui::channels", "payload acceleration")},
    {"applied_force", QT_TRANSLATE_NOOP("posicast::ui::channels", "applied force")},
};

// The simulations' descriptions are English sentences: the sentence is its own key.
constexpr const char* kRigDescriptions[] = {
    QT_TRANSLATE_NOOP("posicast::ui::channels", "Flexible arm: DC motor under a PD loop with a thin beam (seed 000)"),
    QT_TRANSLATE_NOOP("posicast::ui::channels", "Two-staged pendulum on a slider with an uncertain payload (seed 001)"),
};

template <std::size_t N>
const char* lookup(const KeyText (&table)[N], const std::string& key)
{
    for (const KeyText& entry : table)
        if (key == entry.key)
            return entry.text;
    return nullptr;
}

} // namespace

QString channelLabelText(const std::string& key)
{
    const char* text = lookup(kChannelLabels, key);
    return text ? QCoreApplication::translate("posicast::ui::channels", text) : QString::fromStdString(key);
}

QString channelText(const std::string& key, const std::string& name)
{
    return key.empty() ? QString::fromStdString(name) : channelLabelText(key);
}

QString rigDescriptionText(const rig::RigInfo& info)
{
    for (const char* text : kRigDescriptions)
        if (info.description == text)
            return QCoreApplication::translate("posicast::ui::channels", text);
    return QString::fromStdString(info.description);   // a serial rig's, as it announced itself
}

} // namespace posicast::ui
