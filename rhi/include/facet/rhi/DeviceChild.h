#pragma once
// Base of every object a Device creates: it ties the object to its device and keeps the device's count of
// live objects, which leak tests and the device's destructor check.
namespace facet::rhi {

class Device;

class DeviceChild {
public:
    DeviceChild(const DeviceChild&) = delete;
    DeviceChild& operator=(const DeviceChild&) = delete;
    Device& device() const { return *m_device; }

protected:
    explicit DeviceChild(Device& device);
    ~DeviceChild();

private:
    Device* m_device;
};

}  // namespace facet::rhi
