<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS profile for xen: a 32 MB shared-memory segment so that full camera
  images published best-effort (SensorDataQoS) are not dropped (the default
  segment is 512 KB), plus UDPv4 confined to the loopback interface.

  `xen run`, `xen bag play` and `xen bag record` use this file when
  FASTRTPS_DEFAULT_PROFILES_FILE is not set. To run the graph across several
  machines, copy this file, remove the <interfaceWhiteList> and point
  FASTRTPS_DEFAULT_PROFILES_FILE at your copy.
-->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>xen_shm</transport_id>
      <type>SHM</type>
      <segment_size>33554432</segment_size>
      <maxMessageSize>33554432</maxMessageSize>
    </transport_descriptor>
    <transport_descriptor>
      <transport_id>xen_udp_localhost</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList>
        <address>127.0.0.1</address>
      </interfaceWhiteList>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="xen_participant" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>xen_shm</transport_id>
        <transport_id>xen_udp_localhost</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
