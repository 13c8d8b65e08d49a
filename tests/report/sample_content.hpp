// A complete certificate content for the report tests: every mandatory item filled, three
// frequencies, all three signatures, issued.
#pragma once

#include <triaxcal/report/certificate_content.hpp>

namespace triaxcal::report::test {

inline CertificateContent sample_content() {
    CertificateContent c;
    c.number = "TXC-2026-0042";
    c.laboratory = {"Laboratorio di prova accelerometri", "Strada delle Cacce 91, 10135 Torino, Italy",
                    "lab@example.org", "ACCREDIA LAT N° 999"};
    c.place = "At the laboratory: Strada delle Cacce 91, 10135 Torino, Italy";
    c.customer = {"Acme Sensors S.r.l.", "Via Roma 1, 20100 Milano, Italy", "qa@acme.example", ""};
    c.method = "Simultaneous 3-axis comparison calibration on a single-axis vibration exciter "
               "with inclined planes, against a reference accelerometer (TriaxCal method, "
               "INRiM procedure).";
    c.correction_model = "rotation: the planes' spurious motion measured by laser vibrometry "
                         "is projected onto the device's axes and corrected";
    c.planes = {{"P0", 0.0, "2026-12-01", {0.0}},
                {"P35", 35.0, "2026-12-01", {0.0, 90.0, 180.0, 270.0}},
                {"P55", 55.0, "2026-12-02", {0.0, 120.0, 240.0}}};
    c.item = {"3-axis digital MEMS accelerometer", "ST", "LIS3DH", "SN-000123", 16384.0,
              2.0, 6660.0, "No visible damage; connector intact"};
    c.received_on = "2026-12-10";
    c.calibrated_from = "2026-12-15";
    c.calibrated_to = "2026-12-16";
    c.issued_on = "2026-12-18";
    c.unit = "LSB/(m/s^2)";
    for (double f : {10.0, 80.0, 630.0}) {
        FrequencyResult r;
        r.frequency_hz = f;
        r.S = {1671.23 + f * 0.001, 1669.87, 1673.4};
        r.U = {8.4, 8.3, 8.9};
        r.k = {2.0, 2.0, 2.05};
        r.transverse_percent = {{{0.52, -0.31}, {0.12, 1.04}, {-0.77, 0.25}}};
        r.transverse_U_percent = {{{0.2, 0.2}, {0.2, 0.21}, {0.22, 0.2}}};
        r.max_transverse_percent = {0.6, 1.05, 0.81};
        r.deviation_from_nominal_percent = std::array<double, 3>{0.03, -0.05, 0.16};
        r.gum_validated = f != 630.0;
        if (!r.gum_validated) {
            r.gum_not_validated = {"Szx"};
        }
        c.results.push_back(r);
    }
    c.deviations = {"5 Hz was not evaluated: fewer than three accepted positions."};
    c.authorised_by = "Dr. Maria Rossi";
    c.authorised_by_role = "metrologist";
    c.uncertainty_statement =
        "The expanded uncertainty U is the standard uncertainty multiplied by the coverage factor "
        "k, for a coverage probability of about 95 %, evaluated per JCGM 100:2008 and validated by "
        "Monte Carlo per JCGM 101:2008.";
    c.coverage_probability = 0.9545;
    c.conditions = {"(23.1 ± 0.4) °C", "(45 ± 3) %rh", "(1013 ± 2) hPa"};
    c.traceability = {"Brüel & Kjær 8305 s/n 2541711", "INRIM-23-0456", "INRiM", "2026-09-01",
                      "2027-09-01",
                      "Traceable to the SI through the reference accelerometer's calibration by "
                      "primary laser interferometry (ISO 16063-11)."};
    c.session_uuid = "6a1c1f3e-0c2d-4f7e-9a55-3e2b1d0c9f88";
    c.result_revision = 1;
    c.software = "TriaxCal 0.1.0";
    c.signatures = {{"performed", "Luca Bianchi", "operator", "2026-12-16T15:02:11Z"},
                    {"reviewed", "Dr. Maria Rossi", "metrologist", "2026-12-17T09:12:40Z"},
                    {"approved", "Dr. Maria Rossi", "metrologist", "2026-12-18T08:30:05Z"}};
    c.issued_by = "Dr. Maria Rossi";
    return c;
}

} // namespace triaxcal::report::test
