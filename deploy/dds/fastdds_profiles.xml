<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9, one host. See README.md in this directory for why each setting exists. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- UDPv4 only: no shared memory (segments in /dev/shm survive a kill -9, and SHM
           measured no faster here). Initial peers are probed at the ports of participant ids
           0..maxInitialPeersRange (default 4): raised to match Cyclone's 60. -->
      <transport_descriptor>
        <transport_id>cosim_udp_loopback</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>60</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="cosim_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <!-- Loopback has no multicast: discover by unicast on 127.0.0.1. -->
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
        </builtin>
        <userTransports>
          <transport_id>cosim_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
