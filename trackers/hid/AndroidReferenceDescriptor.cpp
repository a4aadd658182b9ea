// The Android head tracker's reference report descriptor (protocol v1.0, Appendix 1 layout) as bytes.
#include <cstdint>
#include <span>

#include "cavern/trackers/hid/AndroidHeadTracker.h"

namespace cavern::hid {
namespace {

// Item by item: prefix byte, then little-endian data (comments name the item and its value).
constexpr uint8_t DESCRIPTOR[] = {
    0x05, 0x20,              // usage page: sensors
    0x09, 0xE1,              // usage: other / custom
    0xA1, 0x01,              // collection: application
    0x85, 0x02,              //   report id 2 (feature, read-only)
    0x0A, 0x08, 0x03,        //   usage: sensor description
    0x15, 0x00,              //   logical min 0
    0x25, 0xFF,              //   logical max 255
    0x75, 0x08,              //   report size 8
    0x95, 0x17,              //   report count 23
    0xB1, 0x03,              //   feature (constant, variable, absolute)
    0x0A, 0x02, 0x03,        //   usage: persistent unique id
    0x15, 0x00, 0x25, 0xFF,  //   logical 0..255
    0x75, 0x08, 0x95, 0x10,  //   8 bits x 16
    0xB1, 0x03,              //   feature (constant, variable, absolute)
    0x85, 0x01,              //   report id 1 (feature, read/write; input)
    0x0A, 0x16, 0x03,        //   usage: reporting state
    0x15, 0x00, 0x25, 0x01,  //   logical 0..1
    0x75, 0x01, 0x95, 0x01,  //   1 bit x 1
    0xA1, 0x02,              //   collection: logical
    0x0A, 0x40, 0x08,        //     usage: no events
    0x0A, 0x41, 0x08,        //     usage: all events
    0xB1, 0x00,              //     feature (data, array, absolute)
    0xC0,                    //   end collection
    0x0A, 0x19, 0x03,        //   usage: power state
    0x15, 0x00, 0x25, 0x01,  //   logical 0..1
    0x75, 0x01, 0x95, 0x01,  //   1 bit x 1
    0xA1, 0x02,              //   collection: logical
    0x0A, 0x55, 0x08,        //     usage: D4 power off
    0x0A, 0x51, 0x08,        //     usage: D0 full power
    0xB1, 0x00,              //     feature (data, array, absolute)
    0xC0,                    //   end collection
    0x0A, 0x0E, 0x03,        //   usage: report interval
    0x15, 0x00, 0x25, 0x3F,  //   logical 0..63
    0x35, 0x0A, 0x45, 0x64,  //   physical 10..100
    0x75, 0x06, 0x95, 0x01,  //   6 bits x 1
    0x66, 0x01, 0x10,        //   unit: seconds (SI linear, time^1)
    0x55, 0x0D,              //   unit exponent -3
    0xB1, 0x02,              //   feature (data, variable, absolute)
    0x0A, 0x44, 0x05,        //   usage: custom value 1 (rotation vector)
    0x16, 0x01, 0x80,        //   logical min -32767
    0x26, 0xFF, 0x7F,        //   logical max 32767
    0x37, 0x60, 0x4F, 0x46, 0xED,  // physical min -314159264
    0x47, 0xA1, 0xB0, 0xB9, 0x12,  // physical max 314159265
    0x55, 0x08,              //   unit exponent -8
    0x75, 0x10, 0x95, 0x03,  //   16 bits x 3
    0x81, 0x02,              //   input (data, variable, absolute)
    0x0A, 0x45, 0x05,        //   usage: custom value 2 (angular velocity)
    0x16, 0x01, 0x80,        //   logical min -32767
    0x26, 0xFF, 0x7F,        //   logical max 32767
    0x35, 0xE0, 0x45, 0x20,  //   physical -32..32
    0x55, 0x00,              //   unit exponent 0
    0x75, 0x10, 0x95, 0x03,  //   16 bits x 3
    0x81, 0x02,              //   input (data, variable, absolute)
    0x0A, 0x46, 0x05,        //   usage: custom value 3 (discontinuity counter)
    0x15, 0x00, 0x25, 0xFF,  //   logical 0..255
    0x35, 0x00, 0x45, 0xFF,  //   physical 0..255
    0x55, 0x00,              //   unit exponent 0
    0x75, 0x08, 0x95, 0x01,  //   8 bits x 1
    0x81, 0x02,              //   input (data, variable, absolute)
    0xC0,                    // end collection
};
static_assert(sizeof(DESCRIPTOR) == 170, "the reference descriptor is 170 bytes");

}  // namespace

std::span<const uint8_t> androidHeadTrackerReferenceDescriptor() noexcept { return DESCRIPTOR; }

}  // namespace cavern::hid
