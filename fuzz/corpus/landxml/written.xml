<?xml version="1.0" encoding="UTF-8"?>
<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://www.landxml.org/schema/LandXML-1.2 http://www.landxml.org/schema/LandXML-1.2/LandXML-1.2.xsd" version="1.2" date="2023-11-14" time="22:13:20" language="English" readOnly="false">
  <Units>
    <Metric linearUnit="meter" areaUnit="squareMeter" volumeUnit="cubicMeter" temperatureUnit="celsius" pressureUnit="milliBars" angularUnit="decimal degrees" directionUnit="decimal degrees"/>
  </Units>
  <Application name="tin" manufacturer="tin" version="0.1.0"/>
  <Surfaces>
    <Surface name="written">
      <Definition surfType="TIN">
        <Pnts>
          <P id="1">0 0 1</P>
          <P id="2">0 1 2</P>
          <P id="3">1 1 3</P>
          <P id="4">1 0 4</P>
          <P id="5">0.5 0.5 5</P>
        </Pnts>
        <Faces>
          <F>1 5 4</F>
          <F>1 2 5</F>
          <F>5 2 3</F>
          <F>5 3 4</F>
        </Faces>
      </Definition>
    </Surface>
  </Surfaces>
</LandXML>
