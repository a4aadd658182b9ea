// The HID driver table: Rift DK2/CV1 sensor interfaces, SpaceMouse models on both vendor ids, Android head trackers.
#include "cavern/trackers/hid/HidDriverTable.h"

#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/RiftDriver.h"
#include "cavern/trackers/hid/SpaceMouse.h"

namespace cavern::hid {
namespace {

std::unique_ptr<HidTrackerDriver> makeRift() { return std::make_unique<RiftDriver>(); }
std::unique_ptr<HidTrackerDriver> makeSpaceMouse() { return std::make_unique<SpaceMouseDriver>(); }
std::unique_ptr<HidTrackerDriver> makeAndroid() { return std::make_unique<AndroidHeadTrackerDriver>(); }

constexpr uint16_t OCULUS = 0x2833;
constexpr uint16_t LOGI = SPACEMOUSE_VID_LOGITECH;
constexpr uint16_t TDX = SPACEMOUSE_VID_3DCONNEXION;

const HidDriverEntry TABLE[] = {
    // Oculus (trackers.md section 2). Interface 0 carries the IMU; CV1 interface 1 is the radio.
    {"rift-dk2-cv1", "Oculus Rift DK2", OCULUS, 0x0021, 0, 0, -1, makeRift},
    {"rift-dk2-cv1", "Oculus Rift DK2", OCULUS, 0x2021, 0, 0, -1, makeRift},
    {"rift-dk2-cv1", "Oculus Rift CV1 (sensors)", OCULUS, 0x0031, 0, 0, 0, makeRift},
    {"", "Oculus Rift CV1 radio (Touch, remote): no driver", OCULUS, 0x0031, 0, 0, 1, nullptr},
    {"", "Oculus Rift DK1 / VRTek WVR: DK1 report format not supported", OCULUS, 0x0001, 0, 0, -1, nullptr},
    // 3Dconnexion (trackers.md section 3), both vendor ids.
    {"spacemouse", "SpaceMouse", LOGI, 0xc603, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "CADMan", LOGI, 0xc605, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceMouse Classic", LOGI, 0xc606, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceBall 5000", LOGI, 0xc621, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceTraveller", LOGI, 0xc623, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpacePilot", LOGI, 0xc625, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceNavigator", LOGI, 0xc626, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceExplorer", LOGI, 0xc627, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceNavigator for Notebooks", LOGI, 0xc628, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpacePilot Pro", LOGI, 0xc629, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceMouse Pro", LOGI, 0xc62b, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceMouse Wireless (cable)", TDX, 0xc62e, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceMouse Wireless (receiver)", TDX, 0xc62f, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceMouse Pro Wireless (cable)", TDX, 0xc631, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceMouse Pro Wireless (receiver)", TDX, 0xc632, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "SpaceMouse Compact", TDX, 0xc635, 0, 0, -1, makeSpaceMouse},
    {"spacemouse", "3Dconnexion Universal Receiver", TDX, 0xc652, 0, 0, -1, makeSpaceMouse},
    // Android head trackers are matched by their collection (Sensors / Other: Custom), any ids; the
    // driver then checks the sensor description string before using one.
    {"android-head-tracker", "Android head tracker (if its sensor description matches)", 0, 0, 0x20, 0xE1, -1,
     makeAndroid},
};

bool matches(const HidDriverEntry& e, const HidDeviceInfo& d) {
  return (e.vendorId == 0 || e.vendorId == d.vendorId) && (e.productId == 0 || e.productId == d.productId) &&
         (e.usagePage == 0 || e.usagePage == d.usagePage) && (e.usage == 0 || e.usage == d.usage) &&
         (e.interfaceNumber < 0 || e.interfaceNumber == d.interfaceNumber);
}

}  // namespace

std::span<const HidDriverEntry> hidDriverTable() noexcept { return TABLE; }

const HidDriverEntry* matchHidDriver(const HidDeviceInfo& device) noexcept {
  for (const auto& e : TABLE)
    if (matches(e, device)) return &e;
  return nullptr;
}

const HidDriverEntry* matchHidDriverByIds(uint16_t vendorId, uint16_t productId) noexcept {
  for (const auto& e : TABLE)
    if (e.vendorId != 0 && e.vendorId == vendorId && e.productId == productId && e.make) return &e;
  return nullptr;
}

}  // namespace cavern::hid
