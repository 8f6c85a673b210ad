<?xml version="1.0" encoding="UTF-8"?>
<omm id="CCSDS_OMM_VERS" version="2.0">
  <header>
    <COMMENT>made up for dipole's tests (tests/data/gen_gp_omm.py)</COMMENT>
    <CREATION_DATE>2026-12-24T00:00:00</CREATION_DATE>
    <ORIGINATOR>DIPOLE</ORIGINATOR>
  </header>
  <body>
    <segment>
      <metadata>
        <OBJECT_NAME>DIPOLE TEST LEO</OBJECT_NAME>
        <OBJECT_ID>2026-001A</OBJECT_ID>
        <CENTER_NAME>EARTH</CENTER_NAME>
        <REF_FRAME>TEME</REF_FRAME>
        <TIME_SYSTEM>UTC</TIME_SYSTEM>
        <MEAN_ELEMENT_THEORY>SGP4</MEAN_ELEMENT_THEORY>
      </metadata>
      <data>
        <meanElements>
          <EPOCH>2026-01-15T12:00:00.000000</EPOCH>
          <MEAN_MOTION units="rev/day">15.50000000</MEAN_MOTION>
          <ECCENTRICITY>0.0005000</ECCENTRICITY>
          <INCLINATION units="deg">51.6000</INCLINATION>
          <RA_OF_ASC_NODE units="deg">120.0000</RA_OF_ASC_NODE>
          <ARG_OF_PERICENTER units="deg">90.0000</ARG_OF_PERICENTER>
          <MEAN_ANOMALY units="deg">270.0000</MEAN_ANOMALY>
        </meanElements>
        <tleParameters>
          <EPHEMERIS_TYPE>0</EPHEMERIS_TYPE>
          <CLASSIFICATION_TYPE>U</CLASSIFICATION_TYPE>
          <NORAD_CAT_ID>69991</NORAD_CAT_ID>
          <ELEMENT_SET_NO>999</ELEMENT_SET_NO>
          <REV_AT_EPOCH>1000</REV_AT_EPOCH>
          <BSTAR>0.00005</BSTAR>
          <MEAN_MOTION_DOT units="rev/day**2">0.00001</MEAN_MOTION_DOT>
          <MEAN_MOTION_DDOT units="rev/day**3">0</MEAN_MOTION_DDOT>
        </tleParameters>
      </data>
    </segment>
  </body>
</omm>
