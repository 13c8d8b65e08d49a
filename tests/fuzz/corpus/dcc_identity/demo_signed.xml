<?xml version="1.0" encoding="UTF-8"?>
<dcc:digitalCalibrationCertificate xmlns:dcc="https://ptb.de/dcc" xmlns:si="https://ptb.de/si" xmlns:triaxcal="https://triaxcal.example/certificate" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="https://ptb.de/dcc https://ptb.de/dcc/v3.1.2/dcc.xsd" schemaVersion="3.1.2">
  <dcc:administrativeData>
    <dcc:dccSoftware>
      <dcc:software>
        <dcc:name>
          <dcc:content lang="en">TriaxCal</dcc:content>
        </dcc:name>
        <dcc:release>0.1.0</dcc:release>
        <dcc:type>application</dcc:type>
      </dcc:software>
    </dcc:dccSoftware>
    <dcc:coreData>
      <dcc:countryCodeISO3166_1>ZZ</dcc:countryCodeISO3166_1>
      <dcc:usedLangCodeISO639_1>en</dcc:usedLangCodeISO639_1>
      <dcc:mandatoryLangCodeISO639_1>en</dcc:mandatoryLangCodeISO639_1>
      <dcc:uniqueIdentifier>TXC-2026-0001</dcc:uniqueIdentifier>
      <dcc:identifications>
        <dcc:identification>
          <dcc:issuer>calibrationLaboratory</dcc:issuer>
          <dcc:value>1e7c8560-4833-4b49-aa5a-c109a1467f7c</dcc:value>
          <dcc:name>
            <dcc:content lang="en">Calibration session</dcc:content>
          </dcc:name>
        </dcc:identification>
        <dcc:identification>
          <dcc:issuer>calibrationLaboratory</dcc:issuer>
          <dcc:value>1</dcc:value>
          <dcc:name>
            <dcc:content lang="en">Revision of the results</dcc:content>
          </dcc:name>
        </dcc:identification>
      </dcc:identifications>
      <dcc:receiptDate>2026-12-18</dcc:receiptDate>
      <dcc:beginPerformanceDate>2026-12-18</dcc:beginPerformanceDate>
      <dcc:endPerformanceDate>2026-12-18</dcc:endPerformanceDate>
      <dcc:performanceLocation>laboratory</dcc:performanceLocation>
    </dcc:coreData>
    <dcc:items>
      <dcc:item>
        <dcc:name>
          <dcc:content lang="en">3-axis digital MEMS accelerometer</dcc:content>
        </dcc:name>
        <dcc:description>
          <dcc:content lang="en">Condition on receipt: Simulated device: as new, no damage</dcc:content>
          <dcc:content lang="en">Full scale: ±4 g</dcc:content>
          <dcc:content lang="en">Nominal output data rate: 6660 Hz</dcc:content>
          <dcc:content lang="en">Declared nominal sensitivity: 8192 LSB/g</dcc:content>
        </dcc:description>
        <dcc:manufacturer>
          <dcc:name>
            <dcc:content lang="en">TriaxCal</dcc:content>
          </dcc:name>
        </dcc:manufacturer>
        <dcc:model>SIM-MEMS6 (simulated)</dcc:model>
        <dcc:identifications>
          <dcc:identification>
            <dcc:issuer>manufacturer</dcc:issuer>
            <dcc:value>SIM-10000001</dcc:value>
            <dcc:name>
              <dcc:content lang="en">Serial number</dcc:content>
            </dcc:name>
          </dcc:identification>
        </dcc:identifications>
      </dcc:item>
    </dcc:items>
    <dcc:calibrationLaboratory>
      <dcc:contact>
        <dcc:name>
          <dcc:content lang="en">TriaxCal demonstration laboratory</dcc:content>
        </dcc:name>
        <dcc:eMail/>
        <dcc:location>
          <dcc:further>
            <dcc:content lang="en">Simulated bench</dcc:content>
          </dcc:further>
        </dcc:location>
      </dcc:contact>
    </dcc:calibrationLaboratory>
    <dcc:respPersons>
      <dcc:respPerson>
        <dcc:person>
          <dcc:name>
            <dcc:content lang="en">Demo Operator</dcc:content>
          </dcc:name>
        </dcc:person>
        <dcc:description>
          <dcc:content lang="en">Signed as performed at 2026-12-18T11:47:37.324Z</dcc:content>
        </dcc:description>
        <dcc:role>operator</dcc:role>
        <dcc:mainSigner>false</dcc:mainSigner>
      </dcc:respPerson>
      <dcc:respPerson>
        <dcc:person>
          <dcc:name>
            <dcc:content lang="en">Demo Metrologist</dcc:content>
          </dcc:name>
        </dcc:person>
        <dcc:description>
          <dcc:content lang="en">Signed as reviewed at 2026-12-18T11:47:37.609Z</dcc:content>
        </dcc:description>
        <dcc:role>metrologist</dcc:role>
        <dcc:mainSigner>false</dcc:mainSigner>
      </dcc:respPerson>
      <dcc:respPerson>
        <dcc:person>
          <dcc:name>
            <dcc:content lang="en">Demo Metrologist</dcc:content>
          </dcc:name>
        </dcc:person>
        <dcc:description>
          <dcc:content lang="en">Signed as approved at 2026-12-18T11:47:37.973Z</dcc:content>
        </dcc:description>
        <dcc:role>metrologist</dcc:role>
        <dcc:mainSigner>true</dcc:mainSigner>
      </dcc:respPerson>
      <dcc:respPerson>
        <dcc:person>
          <dcc:name>
            <dcc:content lang="en">Demo Metrologist</dcc:content>
          </dcc:name>
        </dcc:person>
        <dcc:description>
          <dcc:content lang="en">Issued the certificate on 2026-12-18</dcc:content>
        </dcc:description>
        <dcc:role>issuer</dcc:role>
        <dcc:mainSigner>false</dcc:mainSigner>
      </dcc:respPerson>
    </dcc:respPersons>
    <dcc:customer>
      <dcc:name>
        <dcc:content lang="en">Demonstration customer</dcc:content>
      </dcc:name>
      <dcc:eMail>customer@triaxcal.invalid</dcc:eMail>
      <dcc:location>
        <dcc:countryCode>IT</dcc:countryCode>
        <dcc:further>
          <dcc:content lang="en">Simulated customer, 10135 Torino, Italy</dcc:content>
        </dcc:further>
      </dcc:location>
    </dcc:customer>
    <dcc:statements>
      <dcc:statement refType="triaxcal_scope">
        <dcc:declaration>
          <dcc:content lang="en">The results relate only to the item calibrated.</dcc:content>
        </dcc:declaration>
      </dcc:statement>
      <dcc:statement refType="triaxcal_place">
        <dcc:declaration>
          <dcc:content lang="en">Place of calibration: At the laboratory, Simulated bench</dcc:content>
        </dcc:declaration>
        <dcc:location>
          <dcc:further>
            <dcc:content lang="en">At the laboratory, Simulated bench</dcc:content>
          </dcc:further>
        </dcc:location>
      </dcc:statement>
      <dcc:statement refType="triaxcal_conformity">
        <dcc:declaration>
          <dcc:content lang="en">No statement of conformity to a specification is made.</dcc:content>
        </dcc:declaration>
      </dcc:statement>
      <dcc:statement refType="triaxcal_adjustment">
        <dcc:declaration>
          <dcc:content lang="en">The item was not adjusted: the results are as received.</dcc:content>
        </dcc:declaration>
      </dcc:statement>
      <dcc:statement refType="triaxcal_traceability">
        <dcc:traceable>true</dcc:traceable>
        <dcc:reference>SIM-SR-1001-2026-09-19</dcc:reference>
        <dcc:declaration>
          <dcc:content lang="en">The results are traceable to the International System of Units (SI) through the reference accelerometer TriaxCal simulator SIM-REF 8305 s/n SR-1001, calibrated by TriaxCal simulator (simulated certificate) (certificate SIM-SR-1001-2026-09-19 of 2026-09-19), and through the calibrated instruments of the laboratory. Reference: TriaxCal simulator SIM-REF 8305 s/n SR-1001, certificate SIM-SR-1001-2026-09-19 by TriaxCal simulator (simulated certificate), calibrated on 2026-09-19, next calibration due 2027-09-19.</dcc:content>
        </dcc:declaration>
        <dcc:date>2026-09-19</dcc:date>
      </dcc:statement>
      <dcc:statement refType="triaxcal_uncertainty">
        <dcc:declaration>
          <dcc:content lang="en">The expanded uncertainty U is the standard uncertainty multiplied by the coverage factor k, which for the effective degrees of freedom (Welch-Satterthwaite) gives a coverage probability of about 95.45 %. It was evaluated per JCGM 100:2008 (GUM) with every input of the measurement model (reference, data acquisition, sine fits, quantisation, tilt, rotation, spurious motion, distortion) and validated by a Monte Carlo simulation per JCGM 101:2008; results the validation did not confirm are marked. Transverse uncertainties are those of the transverse elements relative to the main sensitivity.</dcc:content>
        </dcc:declaration>
      </dcc:statement>
      <dcc:statement refType="triaxcal_deviation">
        <dcc:declaration>
          <dcc:content lang="en">Deviations from the method, additions and exclusions: none.</dcc:content>
        </dcc:declaration>
      </dcc:statement>
      <dcc:statement refType="triaxcal_issue">
        <dcc:declaration>
          <dcc:content lang="en">Authorised by Demo Metrologist (metrologist); issued on 2026-12-18 by Demo Metrologist.</dcc:content>
        </dcc:declaration>
        <dcc:date>2026-12-18</dcc:date>
      </dcc:statement>
      <dcc:statement refType="triaxcal_remarks">
        <dcc:declaration>
          <dcc:content lang="en">Demonstration: measured on TriaxCal's simulated bench. The results describe a simulated sensor and are not a calibration of a real item.</dcc:content>
        </dcc:declaration>
      </dcc:statement>
    </dcc:statements>
  </dcc:administrativeData>
  <dcc:measurementResults>
    <dcc:measurementResult>
      <dcc:name>
        <dcc:content lang="en">Sensitivity matrix of the 3-axis accelerometer</dcc:content>
      </dcc:name>
      <dcc:description>
        <dcc:content lang="en">Main sensitivities with their expanded uncertainties and transverse sensitivity ratios per frequency. Unit of the sensitivities: LSB/(m/s^2); LSB, the least significant bit of the item's output code, is a count.</dcc:content>
      </dcc:description>
      <dcc:usedMethods>
        <dcc:usedMethod refType="triaxcal_method">
          <dcc:name>
            <dcc:content lang="en">Calibration method</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Simultaneous comparison calibration of the three axes on a single-axis vibration exciter: the item is mounted on aluminium inclined planes (tilts 0° to 90°) at several rotations, so that one vertical sinusoidal vibration excites all three axes; the reference accelerometer measures the excitation. At each frequency the signals are evaluated by sine approximation and the full 3×3 sensitivity matrix is the least-squares solution over all positions, with one clock phase per position (TriaxCal method after Prato, Mazzoleni, Schiavi, ACTA IMEKO 2020).</dcc:content>
          </dcc:description>
        </dcc:usedMethod>
        <dcc:usedMethod refType="triaxcal_correctionModel">
          <dcc:name>
            <dcc:content lang="en">Correction model</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">rotation: each plane's spurious motion (amplitude and phase along x', y', z', measured by laser vibrometry) is added to the reference acceleration and projected onto the item's axes through the full rotation of each mounting</dcc:content>
          </dcc:description>
        </dcc:usedMethod>
      </dcc:usedMethods>
      <dcc:usedSoftware>
        <dcc:software>
          <dcc:name>
            <dcc:content lang="en">TriaxCal</dcc:content>
          </dcc:name>
          <dcc:release>0.1.0</dcc:release>
          <dcc:type>application</dcc:type>
        </dcc:software>
      </dcc:usedSoftware>
      <dcc:measuringEquipments>
        <dcc:measuringEquipment refType="triaxcal_reference">
          <dcc:name>
            <dcc:content lang="en">TriaxCal simulator SIM-REF 8305 s/n SR-1001</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Reference accelerometer, calibrated by TriaxCal simulator (simulated certificate) on 2026-09-19, next calibration due 2027-09-19</dcc:content>
          </dcc:description>
          <dcc:identifications>
            <dcc:identification>
              <dcc:issuer>other</dcc:issuer>
              <dcc:value>SIM-SR-1001-2026-09-19</dcc:value>
              <dcc:name>
                <dcc:content lang="en">Calibration certificate of the reference (TriaxCal simulator (simulated certificate))</dcc:content>
              </dcc:name>
            </dcc:identification>
          </dcc:identifications>
        </dcc:measuringEquipment>
        <dcc:measuringEquipment refType="triaxcal_inclinedPlane">
          <dcc:name>
            <dcc:content lang="en">Inclined plane P00</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Tilt 0°; spurious motion characterised on 2026-12-18</dcc:content>
          </dcc:description>
          <dcc:identifications>
            <dcc:identification>
              <dcc:issuer>calibrationLaboratory</dcc:issuer>
              <dcc:value>P00</dcc:value>
              <dcc:name>
                <dcc:content lang="en">Plane code</dcc:content>
              </dcc:name>
            </dcc:identification>
          </dcc:identifications>
          <dcc:measuringEquipmentQuantities>
            <dcc:measuringEquipmentQuantity refType="triaxcal_tilt">
              <dcc:name>
                <dcc:content lang="en">Tilt</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>0</si:value>
                <si:unit>\degree</si:unit>
              </si:real>
            </dcc:measuringEquipmentQuantity>
            <dcc:measuringEquipmentQuantity refType="triaxcal_rotations">
              <dcc:name>
                <dcc:content lang="en">Rotations ω of the item mounted on the plane</dcc:content>
              </dcc:name>
              <si:realListXMLList>
                <si:valueXMLList>0</si:valueXMLList>
                <si:unitXMLList>\degree</si:unitXMLList>
              </si:realListXMLList>
            </dcc:measuringEquipmentQuantity>
          </dcc:measuringEquipmentQuantities>
        </dcc:measuringEquipment>
        <dcc:measuringEquipment refType="triaxcal_inclinedPlane">
          <dcc:name>
            <dcc:content lang="en">Inclined plane P15</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Tilt 15°; spurious motion characterised on 2026-12-18</dcc:content>
          </dcc:description>
          <dcc:identifications>
            <dcc:identification>
              <dcc:issuer>calibrationLaboratory</dcc:issuer>
              <dcc:value>P15</dcc:value>
              <dcc:name>
                <dcc:content lang="en">Plane code</dcc:content>
              </dcc:name>
            </dcc:identification>
          </dcc:identifications>
          <dcc:measuringEquipmentQuantities>
            <dcc:measuringEquipmentQuantity refType="triaxcal_tilt">
              <dcc:name>
                <dcc:content lang="en">Tilt</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>15</si:value>
                <si:unit>\degree</si:unit>
              </si:real>
            </dcc:measuringEquipmentQuantity>
            <dcc:measuringEquipmentQuantity refType="triaxcal_rotations">
              <dcc:name>
                <dcc:content lang="en">Rotations ω of the item mounted on the plane</dcc:content>
              </dcc:name>
              <si:realListXMLList>
                <si:valueXMLList>0 45</si:valueXMLList>
                <si:unitXMLList>\degree</si:unitXMLList>
              </si:realListXMLList>
            </dcc:measuringEquipmentQuantity>
          </dcc:measuringEquipmentQuantities>
        </dcc:measuringEquipment>
        <dcc:measuringEquipment refType="triaxcal_inclinedPlane">
          <dcc:name>
            <dcc:content lang="en">Inclined plane P35</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Tilt 35°; spurious motion characterised on 2026-12-18</dcc:content>
          </dcc:description>
          <dcc:identifications>
            <dcc:identification>
              <dcc:issuer>calibrationLaboratory</dcc:issuer>
              <dcc:value>P35</dcc:value>
              <dcc:name>
                <dcc:content lang="en">Plane code</dcc:content>
              </dcc:name>
            </dcc:identification>
          </dcc:identifications>
          <dcc:measuringEquipmentQuantities>
            <dcc:measuringEquipmentQuantity refType="triaxcal_tilt">
              <dcc:name>
                <dcc:content lang="en">Tilt</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>35</si:value>
                <si:unit>\degree</si:unit>
              </si:real>
            </dcc:measuringEquipmentQuantity>
            <dcc:measuringEquipmentQuantity refType="triaxcal_rotations">
              <dcc:name>
                <dcc:content lang="en">Rotations ω of the item mounted on the plane</dcc:content>
              </dcc:name>
              <si:realListXMLList>
                <si:valueXMLList>0 45</si:valueXMLList>
                <si:unitXMLList>\degree</si:unitXMLList>
              </si:realListXMLList>
            </dcc:measuringEquipmentQuantity>
          </dcc:measuringEquipmentQuantities>
        </dcc:measuringEquipment>
        <dcc:measuringEquipment refType="triaxcal_inclinedPlane">
          <dcc:name>
            <dcc:content lang="en">Inclined plane P55</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Tilt 55°; spurious motion characterised on 2026-12-18</dcc:content>
          </dcc:description>
          <dcc:identifications>
            <dcc:identification>
              <dcc:issuer>calibrationLaboratory</dcc:issuer>
              <dcc:value>P55</dcc:value>
              <dcc:name>
                <dcc:content lang="en">Plane code</dcc:content>
              </dcc:name>
            </dcc:identification>
          </dcc:identifications>
          <dcc:measuringEquipmentQuantities>
            <dcc:measuringEquipmentQuantity refType="triaxcal_tilt">
              <dcc:name>
                <dcc:content lang="en">Tilt</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>55</si:value>
                <si:unit>\degree</si:unit>
              </si:real>
            </dcc:measuringEquipmentQuantity>
            <dcc:measuringEquipmentQuantity refType="triaxcal_rotations">
              <dcc:name>
                <dcc:content lang="en">Rotations ω of the item mounted on the plane</dcc:content>
              </dcc:name>
              <si:realListXMLList>
                <si:valueXMLList>0 45</si:valueXMLList>
                <si:unitXMLList>\degree</si:unitXMLList>
              </si:realListXMLList>
            </dcc:measuringEquipmentQuantity>
          </dcc:measuringEquipmentQuantities>
        </dcc:measuringEquipment>
        <dcc:measuringEquipment refType="triaxcal_inclinedPlane">
          <dcc:name>
            <dcc:content lang="en">Inclined plane P75</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Tilt 75°; spurious motion characterised on 2026-12-18</dcc:content>
          </dcc:description>
          <dcc:identifications>
            <dcc:identification>
              <dcc:issuer>calibrationLaboratory</dcc:issuer>
              <dcc:value>P75</dcc:value>
              <dcc:name>
                <dcc:content lang="en">Plane code</dcc:content>
              </dcc:name>
            </dcc:identification>
          </dcc:identifications>
          <dcc:measuringEquipmentQuantities>
            <dcc:measuringEquipmentQuantity refType="triaxcal_tilt">
              <dcc:name>
                <dcc:content lang="en">Tilt</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>75</si:value>
                <si:unit>\degree</si:unit>
              </si:real>
            </dcc:measuringEquipmentQuantity>
            <dcc:measuringEquipmentQuantity refType="triaxcal_rotations">
              <dcc:name>
                <dcc:content lang="en">Rotations ω of the item mounted on the plane</dcc:content>
              </dcc:name>
              <si:realListXMLList>
                <si:valueXMLList>0 45</si:valueXMLList>
                <si:unitXMLList>\degree</si:unitXMLList>
              </si:realListXMLList>
            </dcc:measuringEquipmentQuantity>
          </dcc:measuringEquipmentQuantities>
        </dcc:measuringEquipment>
        <dcc:measuringEquipment refType="triaxcal_inclinedPlane">
          <dcc:name>
            <dcc:content lang="en">Inclined plane P90</dcc:content>
          </dcc:name>
          <dcc:description>
            <dcc:content lang="en">Tilt 90°; spurious motion characterised on 2026-12-18</dcc:content>
          </dcc:description>
          <dcc:identifications>
            <dcc:identification>
              <dcc:issuer>calibrationLaboratory</dcc:issuer>
              <dcc:value>P90</dcc:value>
              <dcc:name>
                <dcc:content lang="en">Plane code</dcc:content>
              </dcc:name>
            </dcc:identification>
          </dcc:identifications>
          <dcc:measuringEquipmentQuantities>
            <dcc:measuringEquipmentQuantity refType="triaxcal_tilt">
              <dcc:name>
                <dcc:content lang="en">Tilt</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>90</si:value>
                <si:unit>\degree</si:unit>
              </si:real>
            </dcc:measuringEquipmentQuantity>
            <dcc:measuringEquipmentQuantity refType="triaxcal_rotations">
              <dcc:name>
                <dcc:content lang="en">Rotations ω of the item mounted on the plane</dcc:content>
              </dcc:name>
              <si:realListXMLList>
                <si:valueXMLList>0</si:valueXMLList>
                <si:unitXMLList>\degree</si:unitXMLList>
              </si:realListXMLList>
            </dcc:measuringEquipmentQuantity>
          </dcc:measuringEquipmentQuantities>
        </dcc:measuringEquipment>
      </dcc:measuringEquipments>
      <dcc:influenceConditions>
        <dcc:influenceCondition refType="triaxcal_temperature">
          <dcc:name>
            <dcc:content lang="en">Ambient temperature</dcc:content>
          </dcc:name>
          <dcc:data>
            <dcc:text>
              <dcc:content lang="en">23.0 °C</dcc:content>
            </dcc:text>
          </dcc:data>
        </dcc:influenceCondition>
        <dcc:influenceCondition refType="triaxcal_humidity">
          <dcc:name>
            <dcc:content lang="en">Relative humidity</dcc:content>
          </dcc:name>
          <dcc:data>
            <dcc:text>
              <dcc:content lang="en">45 %rh</dcc:content>
            </dcc:text>
          </dcc:data>
        </dcc:influenceCondition>
        <dcc:influenceCondition refType="triaxcal_pressure">
          <dcc:name>
            <dcc:content lang="en">Ambient pressure</dcc:content>
          </dcc:name>
          <dcc:data>
            <dcc:text>
              <dcc:content lang="en">1013 hPa</dcc:content>
            </dcc:text>
          </dcc:data>
        </dcc:influenceCondition>
      </dcc:influenceConditions>
      <dcc:results>
        <dcc:result refType="triaxcal_axis_x">
          <dcc:name>
            <dcc:content lang="en">Sensitivity of the x axis</dcc:content>
          </dcc:name>
          <dcc:data>
            <dcc:list>
              <dcc:quantity refType="triaxcal_frequency">
                <dcc:name>
                  <dcc:content lang="en">Frequency</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>10 80 630 2500</si:valueXMLList>
                  <si:unitXMLList>\hertz</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_mainSensitivity">
                <dcc:name>
                  <dcc:content lang="en">Main sensitivity S_xx in LSB/(m/s^2)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>859.831194125271 859.883586149402 851.220424599372 332.681256154327</si:valueXMLList>
                  <si:unitXMLList>\metre\tothe{-1}\second\tothe{2}</si:unitXMLList>
                  <si:expandedUncXMLList>
                    <si:uncertaintyXMLList>2.7412015178239 2.74907466444693 2.75910783910034 1.05475751402314</si:uncertaintyXMLList>
                    <si:coverageFactorXMLList>2.0000027282832 2.00000637014415 2.00086700328555 2.00000247443809</si:coverageFactorXMLList>
                    <si:coverageProbabilityXMLList>0.9545 0.9545 0.9545 0.9545</si:coverageProbabilityXMLList>
                  </si:expandedUncXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Transverse sensitivity ratio S_xy/S_xx</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>0.744369916783946 0.756026416412617 0.75502465846302 0.756768359161784</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatioU">
                <dcc:name>
                  <dcc:content lang="en">Expanded uncertainty of S_xy/S_xx (coverage probability as stated)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>0.619904774600281 0.621190764428208 0.624847404790555 0.636940464009965</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Transverse sensitivity ratio S_xz/S_xx</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>-2.83312136508976 -2.82817744083843 -2.83065369575891 -2.8256246430113</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatioU">
                <dcc:name>
                  <dcc:content lang="en">Expanded uncertainty of S_xz/S_xx (coverage probability as stated)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>0.158267327508515 0.162472809957639 0.160366128401053 0.165729073773288</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_maxTransverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Maximum transverse sensitivity ratio of the x axis</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>2.92927691458848 2.92748417231949 2.92961816286709 2.92520990231832</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_deviationFromNominal">
                <dcc:name>
                  <dcc:content lang="en">Deviation of S_xx from the nominal sensitivity</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>2.93046362144276 2.93673547500037 1.89966768673624 -60.1746992106222</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
            </dcc:list>
          </dcc:data>
        </dcc:result>
        <dcc:result refType="triaxcal_axis_y">
          <dcc:name>
            <dcc:content lang="en">Sensitivity of the y axis</dcc:content>
          </dcc:name>
          <dcc:data>
            <dcc:list>
              <dcc:quantity refType="triaxcal_frequency">
                <dcc:name>
                  <dcc:content lang="en">Frequency</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>10 80 630 2500</si:valueXMLList>
                  <si:unitXMLList>\hertz</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_mainSensitivity">
                <dcc:name>
                  <dcc:content lang="en">Main sensitivity S_yy in LSB/(m/s^2)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>831.858845420364 831.831130079782 823.571524541975 321.85317430072</si:valueXMLList>
                  <si:unitXMLList>\metre\tothe{-1}\second\tothe{2}</si:unitXMLList>
                  <si:expandedUncXMLList>
                    <si:uncertaintyXMLList>6.97974960812617 6.99549515868625 6.95096092776863 2.79176085514481</si:uncertaintyXMLList>
                    <si:coverageFactorXMLList>2.00000245464689 2.00000317082917 2.00000372281989 2.00000245601177</si:coverageFactorXMLList>
                    <si:coverageProbabilityXMLList>0.9545 0.9545 0.9545 0.9545</si:coverageProbabilityXMLList>
                  </si:expandedUncXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Transverse sensitivity ratio S_yx/S_yy</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>-0.673791718748362 -0.681826542674101 -0.674549182331597 -0.698481552845329</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatioU">
                <dcc:name>
                  <dcc:content lang="en">Expanded uncertainty of S_yx/S_yy (coverage probability as stated)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>0.577180497860711 0.577167819375504 0.576612314141648 0.565913434800016</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Transverse sensitivity ratio S_yz/S_yy</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>-0.876493419121689 -0.876187308618689 -0.878189683616777 -0.890589488768027</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatioU">
                <dcc:name>
                  <dcc:content lang="en">Expanded uncertainty of S_yz/S_yy (coverage probability as stated)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>0.236725978811573 0.230836048440733 0.237443844753663 0.245555054328349</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_maxTransverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Maximum transverse sensitivity ratio of the y axis</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>1.10554782529636 1.11022143470543 1.10735437859574 1.13182424305601</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_deviationFromNominal">
                <dcc:name>
                  <dcc:content lang="en">Deviation of S_yy from the nominal sensitivity</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>-0.418108563945208 -0.421426369666766 -1.41018443420948 -61.4709297881328</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
            </dcc:list>
          </dcc:data>
        </dcc:result>
        <dcc:result refType="triaxcal_axis_z">
          <dcc:name>
            <dcc:content lang="en">Sensitivity of the z axis</dcc:content>
          </dcc:name>
          <dcc:data>
            <dcc:list>
              <dcc:quantity refType="triaxcal_frequency">
                <dcc:name>
                  <dcc:content lang="en">Frequency</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>10 80 630 2500</si:valueXMLList>
                  <si:unitXMLList>\hertz</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_mainSensitivity">
                <dcc:name>
                  <dcc:content lang="en">Main sensitivity S_zz in LSB/(m/s^2)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>823.974484575243 824.02312038322 815.72676449601 318.82435710316</si:valueXMLList>
                  <si:unitXMLList>\metre\tothe{-1}\second\tothe{2}</si:unitXMLList>
                  <si:expandedUncXMLList>
                    <si:uncertaintyXMLList>2.60352380418769 2.62006823036201 2.68015211025979 1.00183520026298</si:uncertaintyXMLList>
                    <si:coverageFactorXMLList>2.00000282183683 2.00002720953313 2.00375769564365 2.00000249930604</si:coverageFactorXMLList>
                    <si:coverageProbabilityXMLList>0.9545 0.9545 0.9545 0.9545</si:coverageProbabilityXMLList>
                  </si:expandedUncXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Transverse sensitivity ratio S_zx/S_zz</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>1.66305989380045 1.66192649326891 1.66381715207718 1.66961647596134</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatioU">
                <dcc:name>
                  <dcc:content lang="en">Expanded uncertainty of S_zx/S_zz (coverage probability as stated)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>0.130900116131228 0.141046037945959 0.305967022595608 0.126473994074144</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Transverse sensitivity ratio S_zy/S_zz</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>2.09175410896255 2.07918948224663 2.08236376334243 2.09488574441609</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_transverseRatioU">
                <dcc:name>
                  <dcc:content lang="en">Expanded uncertainty of S_zy/S_zz (coverage probability as stated)</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>0.132857136689573 0.146257455437728 0.19856430865332 0.122684858198045</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_maxTransverseRatio">
                <dcc:name>
                  <dcc:content lang="en">Maximum transverse sensitivity ratio of the z axis</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>2.67230302599261 2.66177169797 2.66543173959264 2.6788365868338</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
              <dcc:quantity refType="triaxcal_deviationFromNominal">
                <dcc:name>
                  <dcc:content lang="en">Deviation of S_zz from the nominal sensitivity</dcc:content>
                </dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>-1.36194605517813 -1.35612385856801 -2.34928131048827 -61.8335097462682</si:valueXMLList>
                  <si:unitXMLList>\percent</si:unitXMLList>
                </si:realListXMLList>
              </dcc:quantity>
            </dcc:list>
          </dcc:data>
        </dcc:result>
      </dcc:results>
      <dcc:measurementMetaData>
        <dcc:metaData refType="triaxcal_gumValidation">
          <dcc:norm>JCGM 101:2008 §8</dcc:norm>
          <dcc:declaration>
            <dcc:content lang="en">At 10 Hz the GUM uncertainty was not validated by Monte Carlo for Sxy, Sxz, Syx, Syy, Syz, Szx, Szy.</dcc:content>
          </dcc:declaration>
          <dcc:valid>false</dcc:valid>
          <dcc:data>
            <dcc:quantity refType="triaxcal_frequency">
              <dcc:name>
                <dcc:content lang="en">Frequency</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>10</si:value>
                <si:unit>\hertz</si:unit>
              </si:real>
            </dcc:quantity>
          </dcc:data>
        </dcc:metaData>
        <dcc:metaData refType="triaxcal_gumValidation">
          <dcc:norm>JCGM 101:2008 §8</dcc:norm>
          <dcc:declaration>
            <dcc:content lang="en">At 80 Hz the GUM uncertainty was not validated by Monte Carlo for Sxx, Sxy, Sxz, Syx, Syy, Syz, Szx, Szy.</dcc:content>
          </dcc:declaration>
          <dcc:valid>false</dcc:valid>
          <dcc:data>
            <dcc:quantity refType="triaxcal_frequency">
              <dcc:name>
                <dcc:content lang="en">Frequency</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>80</si:value>
                <si:unit>\hertz</si:unit>
              </si:real>
            </dcc:quantity>
          </dcc:data>
        </dcc:metaData>
        <dcc:metaData refType="triaxcal_gumValidation">
          <dcc:norm>JCGM 101:2008 §8</dcc:norm>
          <dcc:declaration>
            <dcc:content lang="en">At 630 Hz the GUM uncertainty was not validated by Monte Carlo for Sxy, Sxz, Syx, Syy, Syz, Szx, Szy, Szz.</dcc:content>
          </dcc:declaration>
          <dcc:valid>false</dcc:valid>
          <dcc:data>
            <dcc:quantity refType="triaxcal_frequency">
              <dcc:name>
                <dcc:content lang="en">Frequency</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>630</si:value>
                <si:unit>\hertz</si:unit>
              </si:real>
            </dcc:quantity>
          </dcc:data>
        </dcc:metaData>
        <dcc:metaData refType="triaxcal_gumValidation">
          <dcc:norm>JCGM 101:2008 §8</dcc:norm>
          <dcc:declaration>
            <dcc:content lang="en">At 2500 Hz the GUM uncertainty was not validated by Monte Carlo for Sxx, Sxy, Sxz, Syx, Syy, Syz, Szx, Szy, Szz.</dcc:content>
          </dcc:declaration>
          <dcc:valid>false</dcc:valid>
          <dcc:data>
            <dcc:quantity refType="triaxcal_frequency">
              <dcc:name>
                <dcc:content lang="en">Frequency</dcc:content>
              </dcc:name>
              <si:real>
                <si:value>2500</si:value>
                <si:unit>\hertz</si:unit>
              </si:real>
            </dcc:quantity>
          </dcc:data>
        </dcc:metaData>
      </dcc:measurementMetaData>
    </dcc:measurementResult>
  </dcc:measurementResults>
  <dcc:comment>
    <triaxcal:certificate number="TXC-2026-0001" contentSha256="80c91dcfcfa2b39a306f730673ef0300340d3dc9c7c80b89d3e5a573c1ff6ba9"/>
    <triaxcal:signature><ds:Signature xmlns:ds="http://www.w3.org/2000/09/xmldsig#">
<ds:SignedInfo>
<ds:CanonicalizationMethod Algorithm="http://www.w3.org/2001/10/xml-exc-c14n#"/>
<ds:SignatureMethod Algorithm="http://www.w3.org/2001/04/xmldsig-more#ecdsa-sha256"/>
<ds:Reference URI="">
<ds:Transforms>
<ds:Transform Algorithm="http://www.w3.org/2000/09/xmldsig#enveloped-signature"/>
<ds:Transform Algorithm="http://www.w3.org/2001/10/xml-exc-c14n#"/>
</ds:Transforms>
<ds:DigestMethod Algorithm="http://www.w3.org/2001/04/xmlenc#sha256"/>
<ds:DigestValue>3/cJYptJ1QQHA/oqbGjjPWlwumQQOa6O0oTEgcplmA4=</ds:DigestValue>
</ds:Reference>
</ds:SignedInfo>
<ds:SignatureValue>EtWVVAVdUv5BxLiAfpViCCcAfo8+NDHiYhCDB5BOLztaXc07wgTZqzkLeJzs/qkH
BYW+D0AyONhO92q4WyHOEg==</ds:SignatureValue>
<ds:KeyInfo>
<ds:X509Data>
<ds:X509Certificate>MIICBjCCAa2gAwIBAgIQB0UbiB5lUQavyvyFv/QMOzAKBggqhkjOPQQDAjBlMSow
KAYDVQQKDCFUcmlheENhbCBkZW1vbnN0cmF0aW9uIGxhYm9yYXRvcnkxNzA1BgNV
BAMMLlRyaWF4Q2FsIGRlbW9uc3RyYXRpb24gbGFib3JhdG9yeSBjZXJ0aWZpY2F0
ZXMwHhcNMjYxMjE4MTE0NzM2WhcNMzYxMjE1MTE0NzM2WjBlMSowKAYDVQQKDCFU
cmlheENhbCBkZW1vbnN0cmF0aW9uIGxhYm9yYXRvcnkxNzA1BgNVBAMMLlRyaWF4
Q2FsIGRlbW9uc3RyYXRpb24gbGFib3JhdG9yeSBjZXJ0aWZpY2F0ZXMwWTATBgcq
hkjOPQIBBggqhkjOPQMBBwNCAASxJF/tFI2JgjPcN/brSDx/s3ust6AUD1BrnibU
n51kGnwkpV4DMxH7uBu4JUv1fpoEaq/feLCu2htaJvDEUNOdoz8wPTAMBgNVHRMB
Af8EAjAAMA4GA1UdDwEB/wQEAwIGwDAdBgNVHQ4EFgQUbSMEmYT57FjesTvEtcpV
lIPFmG4wCgYIKoZIzj0EAwIDRwAwRAIgW9fvymexdAOP3ng+oGVoXpyyldX8EXcc
CNElCqTCxmQCIHl24vBsZVRWfWxxThOXuN3RwqMlyv7PTwviPUDlr36y
</ds:X509Certificate>
</ds:X509Data>
</ds:KeyInfo>
</ds:Signature></triaxcal:signature>
  </dcc:comment>
</dcc:digitalCalibrationCertificate>
