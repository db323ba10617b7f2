<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10, one host. See README.md in this directory for why each setting exists. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <!-- Loopback has no multicast here, and by default Cyclone picks a non-loopback
           multicast-capable interface: pin it to lo so it sees the Fast DDS participants. -->
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <!-- Unicast discovery: each participant takes a free index (port), and peers are probed
           at the ports of indices 0..MaxAutoParticipantIndex. The default (9) is too few for
           ~15 participants of both vendors sharing the same port space. -->
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
