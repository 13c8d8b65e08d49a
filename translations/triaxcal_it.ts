<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+59"/>
        <source>Calibration of 3-axis accelerometers on a vibration exciter.</source>
        <translation>Taratura di accelerometri triassiali su eccitatore di vibrazioni.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The database file.</source>
        <translation>Il file del database.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Offer the short sweep (4 frequencies) first.</source>
        <translation>Proponi prima la scansione breve (4 frequenze).</translation>
    </message>
    <message>
        <location line="+49"/>
        <location line="+9"/>
        <source>TriaxCal</source>
        <translation>TriaxCal</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>The database %1 cannot be opened:
%2</source>
        <translation>Impossibile aprire il database %1:
%2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The saved bench cannot be used, so the simulated rig is used instead; correct it under Settings.
%1</source>
        <translation>Il banco salvato non si può usare, quindi si usa il banco simulato; correggilo in Impostazioni.
%1</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::AimView</name>
    <message>
        <location filename="../ui/src/aim_view.cpp" line="+53"/>
        <source>Laser aiming illustration</source>
        <translation>Illustrazione del puntamento del laser</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Plane %1 tilted %2°, laser along %3</source>
        <translation>Piano %1 inclinato di %2°, laser lungo %3</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Side view of %1, tilt α = %2°</source>
        <translation>Vista laterale del piano %1, inclinazione α = %2°</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Top view: laser along %1</source>
        <translation>Vista dall’alto: laser lungo %1</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::AuditView</name>
    <message>
        <location filename="../ui/src/audit_view.cpp" line="+22"/>
        <source>Insert</source>
        <translation>Inserimento</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Update</source>
        <translation>Modifica</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete</source>
        <translation>Eliminazione</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>yes</source>
        <translation>sì</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location line="+75"/>
        <source>When</source>
        <translation>Data e ora</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Who</source>
        <translation>Utente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>What</source>
        <translation>Operazione</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Old value</source>
        <translation>Valore precedente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>New value</source>
        <translation>Nuovo valore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reason</source>
        <translation>Motivo</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Select a record to see its history.</source>
        <translation>Seleziona un record per vederne il registro delle modifiche.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The history could not be read: %1</source>
        <translation>Impossibile leggere il registro delle modifiche: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This record has no history yet.</source>
        <translation>Per questo record non è ancora registrata alcuna modifica.</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n change(s), newest first.</source>
        <translation>
            <numerusform>%n modifica, dalla più recente.</numerusform>
            <numerusform>%n modifiche, dalla più recente.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::CalibratePage</name>
    <message>
        <location filename="../ui/src/calibrate_page.cpp" line="+40"/>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>&lt;h2&gt;New calibration&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Nuova taratura&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+96"/>
        <source> °C</source>
        <translation> °C</translation>
    </message>
    <message>
        <location line="-90"/>
        <location line="+95"/>
        <source> %RH</source>
        <translation> %RH</translation>
    </message>
    <message>
        <location line="-94"/>
        <source>&amp;Device under test:</source>
        <translation>&amp;Dispositivo in taratura:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>C&amp;ustomer:</source>
        <translation>C&amp;liente:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reference sensor:</source>
        <translation>Sensore di &amp;riferimento:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Plan:</source>
        <translation>&amp;Programma di misura:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Temperature:</source>
        <translation>&amp;Temperatura:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Humidity:</source>
        <translation>&amp;Umidità:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Start the calibration</source>
        <translation>&amp;Avvia la taratura</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Operator</source>
        <translation>Istruzioni per l’operatore</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+324"/>
        <source>Preparing…</source>
        <translation>Preparazione…</translation>
    </message>
    <message>
        <location line="-321"/>
        <source>&amp;Done, continue</source>
        <translation>&amp;Fatto, continua</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Not now (pause)</source>
        <translation>&amp;Non ora (pausa)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Abort</source>
        <translation>&amp;Interrompi</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Show the &amp;results</source>
        <translation>Mostra i &amp;risultati</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Continue the calibration</source>
        <translation>&amp;Continua la taratura</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Re-&amp;measure the given-up points</source>
        <translation>Misura di nuovo i punti a&amp;bbandonati</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;New calibration</source>
        <translation>&amp;Nuova taratura</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Environmental conditions at the end</source>
        <translation>Condizioni ambientali al termine</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Record the con&amp;ditions</source>
        <translation>Re&amp;gistra le condizioni</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>T&amp;emperature:</source>
        <translation>T&amp;emperatura:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>H&amp;umidity:</source>
        <translation>U&amp;midità:</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Measuring…</source>
        <translation>Misura in corso…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Pausing after the point being measured…</source>
        <translation>Messa in pausa al termine del punto in corso di misura…</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 ω=%2° at %3 Hz, attempt %4 rejected: %5</source>
        <translation>%1 ω=%2° a %3 Hz, tentativo %4 scartato: %5</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Evaluating %1 Hz (%2 of %3)…</source>
        <translation>Elaborazione a %1 Hz (%2 di %3)…</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>With real instruments, choose a device and a reference sensor entered under Devices and customers and Reference sensors.</source>
        <translation>Con strumenti reali, scegliere un dispositivo e un sensore di riferimento inseriti in Dispositivi e clienti e in Sensori di riferimento.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This reference sensor is past its due date: have it recalibrated and enter its new certificate under Reference sensors, or choose another.</source>
        <translation>La taratura di questo sensore di riferimento è scaduta: fallo ritarare e inserisci il nuovo certificato di taratura in Sensori di riferimento, oppure scegline un altro.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 point(s) of this calibration were given up after every attempt was rejected (the log above says why). Once the cause is fixed, they can be measured again: one more attempt each.</source>
        <translation>%1 punto/i di questa taratura sono stati abbandonati dopo che ogni tentativo è stato scartato (il registro qui sopra dice perché). Rimossa la causa, si possono misurare di nuovo: un tentativo in più ciascuno.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>They cannot be measured again: %1</source>
        <translation>Non si possono misurare di nuovo: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Recorded.</source>
        <translation>Condizioni registrate.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Not recorded: %1</source>
        <translation>Condizioni non registrate: %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 %2 (the simulated rig&apos;s MEMS, entered at start)</source>
        <translation>%1 %2 (il MEMS del banco simulato, inserito all’avvio)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>(none: the laboratory&apos;s own)</source>
        <translation>(nessuno: di proprietà del laboratorio)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>due %1</source>
        <translation>scadenza %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no calibration</source>
        <translation>nessuna taratura</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 %2 (the simulated reference, entered at start)</source>
        <translation>%1 %2 (il riferimento simulato, inserito all’avvio)</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Environment: %1 °C, %2 %RH</source>
        <translation>Condizioni ambientali: %1 °C, %2 %RH</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>On the bench configured under Settings</source>
        <translation>Sul banco configurato in Impostazioni</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Continuing the calibration from its last committed point</source>
        <translation>Ripresa della taratura dall’ultimo punto registrato</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Starting…</source>
        <translation>Avvio…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A calibration is already running.</source>
        <translation>Una taratura è già in corso.</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>%1 of %2 points</source>
        <translation>%1 di %2 punti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 of %3</source>
        <translation>%1: %2 di %3</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, about %1 left</source>
        <translation>, ancora circa %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&lt;b&gt;The calibration stopped.&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;La taratura si è fermata.&lt;/b&gt; %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b&gt;The calibration is complete.&lt;/b&gt; Every point is recorded and the results are evaluated.</source>
        <translation>&lt;b&gt;La taratura è completa.&lt;/b&gt; Tutti i punti sono registrati e i risultati sono stati elaborati.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b&gt;The calibration is paused&lt;/b&gt; (%1). Everything measured so far is kept; continue when ready.</source>
        <translation>&lt;b&gt;La taratura è in pausa&lt;/b&gt; (%1). Tutte le misure eseguite finora sono conservate; riprendi quando tutto è pronto.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;The calibration was aborted.&lt;/b&gt; The points measured are kept in the database.</source>
        <translation>&lt;b&gt;La taratura è stata interrotta.&lt;/b&gt; I punti misurati restano nel database.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Recorded and evaluated.</source>
        <translation>Dati registrati ed elaborati.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::CalibrationRunner</name>
    <message>
        <location filename="../ui/src/calibration_runner.cpp" line="+256"/>
        <location line="+43"/>
        <source>The database %1 cannot be opened: %2</source>
        <translation>Impossibile aprire il database %1: %2</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>The calibration was recorded, but its evaluation failed: %1</source>
        <translation>La taratura è stata registrata, ma la sua elaborazione non è riuscita: %1</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::CertificateDetailsForm</name>
    <message>
        <location filename="../ui/src/review_certificate.cpp" line="+33"/>
        <source>Certificate details</source>
        <translation>Dati del certificato</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>e.g. no visible damage</source>
        <translation>per es. nessun danno visibile</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>One per line; none when empty</source>
        <translation>Uno per riga; nessuno se vuoto</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>At the laboratory</source>
        <translation>Presso il laboratorio</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>What the reissue corrects</source>
        <translation>Che cosa corregge la riemissione</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Received on:</source>
        <translation>Data di &amp;ricevimento:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Condition on receipt:</source>
        <translation>&amp;Condizioni al ricevimento:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Deviations:</source>
        <translation>Scos&amp;tamenti dal metodo:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>R&amp;emarks:</source>
        <translation>&amp;Note:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Place:</source>
        <translation>&amp;Luogo:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reason for the &amp;reissue:</source>
        <translation>&amp;Motivo della riemissione:</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Prepare &amp;reissue</source>
        <translation>&amp;Prepara la riemissione</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Prepare &amp;draft</source>
        <translation>&amp;Prepara la bozza</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A new draft that corrects the issued certificate; it is signed and issued again</source>
        <translation>Una nuova bozza che corregge il certificato emesso; viene firmata ed emessa di nuovo</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The certificate draft from the records and these details, for review</source>
        <translation>La bozza del certificato, ricavata dalle registrazioni e da questi dati, da sottoporre a riesame</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::CertificatePreview</name>
    <message>
        <location line="+33"/>
        <source>The certificate cannot be shown: its PDF cannot be read.</source>
        <translation>Impossibile mostrare il certificato: il suo PDF non è leggibile.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a calibration to see its certificate.</source>
        <translation>Scegli una taratura per vederne il certificato.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::CharacterisationWizard</name>
    <message>
        <location filename="../ui/src/characterisation_wizard.cpp" line="+44"/>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>&lt;h2&gt;Characterise a plane&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Caratterizzazione di un piano&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The laser vibrometer measures the plane&apos;s motion at the MEMS position along x′, then y′, then z′, at every frequency: the spurious components the calibrations correct for.</source>
        <translation>Il vibrometro laser misura il moto del piano nella posizione del MEMS lungo x′, poi y′, poi z′, a ogni frequenza: sono le componenti spurie che le tarature correggono.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Full sweep: 29 frequencies, 5 Hz to 3150 Hz</source>
        <translation>Scansione in frequenza completa: 29 frequenze, da 5 Hz a 3150 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Short sweep: 10, 80, 630 and 2500 Hz</source>
        <translation>Scansione in frequenza ridotta: 10, 80, 630 e 2500 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>P&amp;lane:</source>
        <translation>&amp;Piano:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reference sensor:</source>
        <translation>Sensore di &amp;riferimento:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Frequencies:</source>
        <translation>&amp;Frequenze:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Start the characterisation</source>
        <translation>A&amp;vvia la caratterizzazione</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Operator</source>
        <translation>Istruzioni per l’operatore</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+211"/>
        <source>Preparing…</source>
        <translation>Preparazione…</translation>
    </message>
    <message>
        <location line="-208"/>
        <source>&amp;Done, the laser is aimed</source>
        <translation>&amp;Fatto, il laser è puntato</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Not now (stop)</source>
        <translation>&amp;Non ora (arresta)</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+76"/>
        <location line="+119"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <location line="-193"/>
        <source>&amp;Abort</source>
        <translation>&amp;Interrompi</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Frequency (Hz)</source>
        <translation>Frequenza (Hz)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Laser along</source>
        <translation>Direzione del laser</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>planned</source>
        <translation>previsti</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>measured</source>
        <translation>misurati</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rejected, measured again</source>
        <translation>scartati, misurati di nuovo</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>C&amp;haracterise another plane</source>
        <translation>Caratterizza un altro &amp;piano</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Measuring…</source>
        <translation>Misura in corso…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Continuing…</source>
        <translation>Ripresa…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Pausing after the point being measured…</source>
        <translation>Messa in pausa al termine del punto in corso di misura…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Aborting…</source>
        <translation>Interruzione…</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;Resume</source>
        <translation>&amp;Riprendi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Paused before the next point: resume when ready.</source>
        <translation>In pausa prima del punto successivo: riprendi quando tutto è pronto.</translation>
    </message>
    <message>
        <location line="+26"/>
        <location line="+10"/>
        <source>%1 (%2°)</source>
        <translation>%1 (%2°)</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>%1 %2 (the simulated reference)</source>
        <translation>%1 %2 (il riferimento simulato)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 %2, due %3</source>
        <translation>%1 %2, scadenza %3</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>There is no plane to characterise: add the bench&apos;s planes first.</source>
        <translation>Non c’è alcun piano da caratterizzare: aggiungi prima i piani del banco.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No reference sensor has a valid calibration: enter its certificate under Reference sensors.</source>
        <translation>Nessun sensore di riferimento ha una taratura valida: inserisci il suo certificato di taratura in Sensori di riferimento.</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Starting…</source>
        <translation>Avvio…</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>A characterisation is already running.</source>
        <translation>Una caratterizzazione è già in corso.</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Aim the laser vibrometer at plane %1 along %2, on the target at the MEMS position. The reference accelerometer stays on the table.</source>
        <translation>Punta il vibrometro laser sul piano %1 lungo %2, sul bersaglio nella posizione del MEMS. L’accelerometro di riferimento resta sulla tavola dell’eccitatore.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1 of %2 points</source>
        <translation>%1 di %2 punti</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>, about %1 left</source>
        <translation>, ancora circa %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&lt;b&gt;The characterisation stopped.&lt;/b&gt; %1 Nothing was stored; characterise the plane again.</source>
        <translation>&lt;b&gt;La caratterizzazione si è fermata.&lt;/b&gt; %1 Non è stato registrato nulla; caratterizza di nuovo il piano.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b&gt;The characterisation was aborted.&lt;/b&gt; Nothing was stored; the plane keeps its previous characterisation.</source>
        <translation>&lt;b&gt;La caratterizzazione è stata interrotta.&lt;/b&gt; Non è stato registrato nulla; il piano mantiene la caratterizzazione precedente.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;The characterisation was stopped&lt;/b&gt; when the laser could not be aimed. Nothing was stored; start again when ready.</source>
        <translation>&lt;b&gt;La caratterizzazione è stata arrestata&lt;/b&gt; perché non è stato possibile puntare il laser. Non è stato registrato nulla; ricomincia quando tutto è pronto.</translation>
    </message>
    <message numerus="yes">
        <location line="+9"/>
        <source>&lt;b&gt;Plane %1 is characterised&lt;/b&gt; at %n frequencies; this is now its current characterisation.</source>
        <translation>
            <numerusform>&lt;b&gt;Il piano %1 è caratterizzato&lt;/b&gt; a %n frequenza; questa è ora la sua caratterizzazione attuale.</numerusform>
            <numerusform>&lt;b&gt;Il piano %1 è caratterizzato&lt;/b&gt; a %n frequenze; questa è ora la sua caratterizzazione attuale.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&lt;b&gt;The characterisation was stored&lt;/b&gt;, but it cannot be read back: %1</source>
        <translation>&lt;b&gt;La caratterizzazione è stata registrata&lt;/b&gt;, ma non è possibile rileggerla: %1</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::DevicesPage</name>
    <message>
        <location filename="../ui/src/devices_page.cpp" line="+82"/>
        <source>Sign in to see and edit devices and customers.</source>
        <translation>Accedi per vedere e modificare dispositivi e clienti.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Devices</source>
        <translation>&amp;Dispositivi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>C&amp;ustomers</source>
        <translation>&amp;Clienti</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Manufacturer</source>
        <translation>Costruttore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Model</source>
        <translation>Modello</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Serial</source>
        <translation>Matricola</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Customer</source>
        <translation>Cliente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>LSB/g</source>
        <translation>LSB/g</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Range (±g)</source>
        <translation>Campo di misura (±g)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Data rate (Hz)</source>
        <translation>Frequenza dati (Hz)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Notes</source>
        <translation>Note</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;Add as new device</source>
        <translation>&amp;Aggiungi come nuovo dispositivo</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+51"/>
        <source>&amp;Save changes to selected</source>
        <translation>&amp;Salva le modifiche alla riga selezionata</translation>
    </message>
    <message>
        <location line="-46"/>
        <source>Ma&amp;nufacturer:</source>
        <translation>C&amp;ostruttore:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Model:</source>
        <translation>&amp;Modello:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;erial:</source>
        <translation>Ma&amp;tricola:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cus&amp;tomer:</source>
        <translation>Clie&amp;nte:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Nominal scale (&amp;LSB/g):</source>
        <translation>Fattore di scala nominale (&amp;LSB/g):</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Range (±g):</source>
        <translation>Campo di misu&amp;ra (±g):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Output data rate (&amp;Hz):</source>
        <translation>Frequenza dei dati in uscita (&amp;Hz):</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>N&amp;otes:</source>
        <translation>Not&amp;e:</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+43"/>
        <source>Reason for the c&amp;hange:</source>
        <translation>Moti&amp;vo della modifica:</translation>
    </message>
    <message>
        <location line="-30"/>
        <source>History of the selected device</source>
        <translation>Registro delle modifiche del dispositivo selezionato</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Address</source>
        <translation>Indirizzo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Contact</source>
        <translation>Contatto</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Add as new customer</source>
        <translation>&amp;Aggiungi come nuovo cliente</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A&amp;ddress:</source>
        <translation>&amp;Indirizzo:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Contact:</source>
        <translation>Con&amp;tatto:</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>History of the selected customer</source>
        <translation>Registro delle modifiche del cliente selezionato</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>No customer</source>
        <translation>Nessun cliente</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Fill in a new device, or select one in the table to edit it.</source>
        <translation>Compila i dati di un nuovo dispositivo, oppure selezionane uno nella tabella per modificarlo.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Device %1 %2 %3</source>
        <translation>Dispositivo %1 %2 %3</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Fill in a new customer, or select one in the table to edit it.</source>
        <translation>Compila i dati di un nuovo cliente, oppure selezionane uno nella tabella per modificarlo.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Customer %1</source>
        <translation>Cliente %1</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Model: enter the model of the device.</source>
        <translation>Modello: inserisci il modello del dispositivo.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Serial: enter the serial number of the device.</source>
        <translation>Matricola: inserisci il numero di serie del dispositivo.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Nominal scale (LSB/g): enter a number greater than 0, e.g. 16384.</source>
        <translation>Fattore di scala nominale (LSB/g): inserisci un numero maggiore di 0, per es. 16384.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Range (±g): enter the full scale as a number greater than 0, e.g. 2.</source>
        <translation>Campo di misura (±g): inserisci il fondo scala come numero maggiore di 0, per es. 2.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Output data rate (Hz): enter a number greater than 0, e.g. 1600.</source>
        <translation>Frequenza dei dati in uscita (Hz): inserisci un numero maggiore di 0, per es. 1600.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Device %1 %2 added.</source>
        <translation>Dispositivo %1 %2 aggiunto.</translation>
    </message>
    <message>
        <location line="+16"/>
        <location line="+58"/>
        <source>Reason for the change: enter it; the history keeps it.</source>
        <translation>Motivo della modifica: inseriscilo; viene conservato nel registro delle modifiche.</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Device %1 %2 saved.</source>
        <translation>Dispositivo %1 %2 salvato.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Name: enter the name of the customer.</source>
        <translation>Nome: inserisci il nome del cliente.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Customer %1 added.</source>
        <translation>Cliente %1 aggiunto.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Customer %1 saved.</source>
        <translation>Cliente %1 salvato.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::FirstStartPage</name>
    <message>
        <location filename="../ui/src/first_start_page.cpp" line="+26"/>
        <source>Welcome to TriaxCal</source>
        <translation>Ti diamo il benvenuto in TriaxCal</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This database is new. Enter your laboratory, as it will appear on certificates, and its first administrator, who can then add the other users.</source>
        <translation>Questo database è nuovo. Inserisci i dati del laboratorio, come compariranno sui certificati di taratura, e il suo primo amministratore, che potrà poi aggiungere gli altri utenti.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Laboratory</source>
        <translation>Laboratorio</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>For example ACCREDIA LAT N° 123</source>
        <translation>Ad esempio ACCREDIA LAT N° 123</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Name:</source>
        <translation>&amp;Nome:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A&amp;ddress:</source>
        <translation>&amp;Indirizzo:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A&amp;ccreditation:</source>
        <translation>&amp;Accreditamento:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>C&amp;ontact:</source>
        <translation>Con&amp;tatto:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Administrator</source>
        <translation>Amministratore</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>At least %1 characters, not the username.</source>
        <translation>Almeno %1 caratteri, diversa dal nome utente.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Username:</source>
        <translation>Nome &amp;utente:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Full name:</source>
        <translation>Nome &amp;completo:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Repeat password:</source>
        <translation>&amp;Ripeti la password:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Create &amp;laboratory</source>
        <translation>Crea il &amp;laboratorio</translation>
    </message>
    <message>
        <location line="+65"/>
        <location line="+37"/>
        <source>The two passwords differ.</source>
        <translation>Le due password non coincidono.</translation>
    </message>
    <message>
        <location line="-26"/>
        <source>Saving…</source>
        <translation>Salvataggio…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Enter the laboratory&apos;s name.</source>
        <translation>Inserisci il nome del laboratorio.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Enter a username for the administrator.</source>
        <translation>Inserisci un nome utente per l’amministratore.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>This database already has users: sign in instead.</source>
        <translation>Questo database contiene già degli utenti: accedi con il tuo account.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::GuideViewer</name>
    <message>
        <location filename="../ui/src/guide_viewer.cpp" line="+150"/>
        <source>Metrologist&apos;s guide</source>
        <translation>Guida del metrologo</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Administrator&apos;s guide</source>
        <translation>Guida dell’amministratore</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Operator&apos;s guide</source>
        <translation>Guida dell’operatore</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>&lt;h2&gt;The guide is not here&lt;/h2&gt;&lt;p&gt;%1 was not found in any of the folders where TriaxCal looks for its guides:&lt;/p&gt;&lt;ul&gt;%2&lt;/ul&gt;&lt;p&gt;The Debian package installs them in /usr/share/triaxcal/docs; the environment variable TRIAXCAL_DOCS_DIR names another folder.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;La guida non è qui&lt;/h2&gt;&lt;p&gt;%1 non si trova in nessuna delle cartelle in cui TriaxCal cerca le sue guide:&lt;/p&gt;&lt;ul&gt;%2&lt;/ul&gt;&lt;p&gt;Il pacchetto Debian le installa in /usr/share/triaxcal/docs; la variabile d’ambiente TRIAXCAL_DOCS_DIR indica un’altra cartella.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+33"/>
        <location line="+15"/>
        <source>%1 cannot be opened on this computer.</source>
        <translation>Impossibile aprire %1 su questo computer.</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>The link leads to %1, which is not there.</source>
        <translation>Il collegamento porta a %1, che non esiste.</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Guide not found</source>
        <translation>Guida non trovata</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 — TriaxCal</source>
        <translation>%1 — TriaxCal</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Back</source>
        <translation>Indietro</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The page shown before (%1)</source>
        <translation>La pagina mostrata prima (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Forward</source>
        <translation>Avanti</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The page shown next (%1)</source>
        <translation>La pagina mostrata dopo (%1)</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::HomePage</name>
    <message>
        <location filename="../ui/src/home_page.cpp" line="+48"/>
        <source>&amp;New calibration</source>
        <translation>&amp;Nuova taratura</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Continue</source>
        <translation>Da riprendere</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recent calibrations</source>
        <translation>Tarature recenti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warnings</source>
        <translation>Avvisi</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&lt;h2&gt;Welcome, %1&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Ti diamo il benvenuto, %1&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h2&gt;Welcome&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Ti diamo il benvenuto&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Continue the calibration of %1, %2 of %3 points done</source>
        <translation>Riprendi la taratura di %1, eseguiti %2 punti su %3</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>No calibration is waiting to be continued.</source>
        <translation>Nessuna taratura da riprendere.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1, completed %2</source>
        <translation>%1, completata il %2</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Reference sensor %1 has no valid calibration.</source>
        <translation>Il sensore di riferimento %1 non ha una taratura valida.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reference sensor %1 was due for calibration on %2: it cannot be used until it is recalibrated.</source>
        <translation>La taratura del sensore di riferimento %1 è scaduta il %2: il sensore non può essere usato finché non viene ritarato.</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>Reference sensor %1 is due for calibration in %n day(s), on %2.</source>
        <translation>
            <numerusform>La taratura del sensore di riferimento %1 scade tra %n giorno, il %2.</numerusform>
            <numerusform>La taratura del sensore di riferimento %1 scade tra %n giorni, il %2.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Plane %1 has no characterisation: it is characterised before its first calibration.</source>
        <translation>Il piano %1 non ha ancora una caratterizzazione: verrà caratterizzato prima di essere usato per la prima taratura.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plane %1 has no characterisation: characterise it under Planes before a calibration uses it.</source>
        <translation>Il piano %1 non ha ancora una caratterizzazione: caratterizzalo in Piani prima che una taratura lo usi.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Plane %1 was last characterised on %2, over a year ago.</source>
        <translation>L’ultima caratterizzazione del piano %1 risale al %2, oltre un anno fa.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Nothing needs attention.</source>
        <translation>Nessun elemento richiede attenzione.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>exciter</source>
        <translation>eccitatore</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DAQ</source>
        <translation>DAQ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>vibrometer</source>
        <translation>vibrometro</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MEMS board</source>
        <translation>scheda MEMS</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>planes and mounting</source>
        <translation>piani e montaggio</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Getting started</source>
        <translation>Per iniziare</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>What a new laboratory does before its first calibration. This list disappears once a calibration has been completed.</source>
        <translation>Che cosa fa un nuovo laboratorio prima della sua prima taratura. Questo elenco scompare quando una taratura è stata completata.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>The bench</source>
        <translation>Il banco di misura</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A reference sensor</source>
        <translation>Un sensore di riferimento</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reference sensors</source>
        <translation>Sensori di riferimento</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Operators and metrologists</source>
        <translation>Operatori e metrologi</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Users</source>
        <translation>Utenti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The device and its customer</source>
        <translation>Il dispositivo e il suo cliente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Devices and customers</source>
        <translation>Dispositivi e clienti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first calibration</source>
        <translation>La prima taratura</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Calibrate</source>
        <translation>Taratura</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>✓ Done</source>
        <translation>✓ Fatto</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>To do</source>
        <translation>Da fare</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>A metrologist or an administrator does this; you are signed in as an operator.</source>
        <translation>Se ne occupa un metrologo o un amministratore; hai eseguito l’accesso come operatore.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The saved bench cannot be read (%1): correct it under Settings.</source>
        <translation>Il banco di misura salvato non è leggibile (%1): correggilo in Impostazioni.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The simulated rig is in use: it is the default until the instruments are configured under Settings. Calibrations on it are demonstrations.</source>
        <translation>È in uso il banco simulato: è quello predefinito finché gli strumenti non vengono configurati in Impostazioni. Le tarature eseguite su di esso sono dimostrazioni.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Configured: %1.</source>
        <translation>Configurati: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Still simulated: %1.</source>
        <translation>Ancora simulati: %1.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>%1 %2, certificate %3, valid until %4.</source>
        <translation>%1 %2, certificato %3, valido fino al %4.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No reference sensor has a valid calibration certificate: enter its new certificate (the sensitivity table) under Reference sensors.</source>
        <translation>Nessun sensore di riferimento ha un certificato di taratura valido: inserisci il nuovo certificato (la tabella delle sensibilità) in Sensori di riferimento.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Enter the reference accelerometer and its calibration certificate (the sensitivity table) under Reference sensors.</source>
        <translation>Inserisci l’accelerometro di riferimento e il suo certificato di taratura (la tabella delle sensibilità) in Sensori di riferimento.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>On the simulated rig, the first calibration enters the simulated reference if there is none.</source>
        <translation>Con il banco simulato, se non ce n’è nessuno, la prima taratura inserisce il sensore di riferimento simulato.</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Operators: %1; metrologists: %2.</source>
        <translation>Operatori: %1; metrologi: %2.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add at least one operator, who runs the calibrations, and one metrologist, who reviews and approves them, besides the administrator.</source>
        <translation>Oltre all’amministratore, aggiungi almeno un operatore, che esegue le tarature, e un metrologo, che le riesamina e le approva.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>An operator is missing.</source>
        <translation>Manca un operatore.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A metrologist is missing.</source>
        <translation>Manca un metrologo.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Ask an administrator to add them.</source>
        <translation>Chiedi a un amministratore di aggiungerli.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ask the administrator (%1) to add them.</source>
        <translation>Chiedi all’amministratore (%1) di aggiungerli.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>the laboratory&apos;s own</source>
        <translation>di proprietà del laboratorio</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>customer %1</source>
        <translation>cliente %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 %2 %3 (%4).</source>
        <translation>%1 %2 %3 (%4).</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>%n device(s) in all.</source>
        <translation>
            <numerusform>%n dispositivo in tutto.</numerusform>
            <numerusform>%n dispositivi in tutto.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Enter the accelerometer to calibrate under Devices and customers, with its customer unless it is the laboratory&apos;s own.</source>
        <translation>Inserisci l’accelerometro da tarare in Dispositivi e clienti, con il suo cliente, a meno che non sia di proprietà del laboratorio.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>On the simulated rig, the first calibration enters the simulated MEMS if there is none.</source>
        <translation>Con il banco simulato, se non ce n’è nessuno, la prima taratura inserisce il MEMS simulato.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Under Calibrate, choose the device, the reference sensor and the plan, then follow the prompts. The planes are characterised with the laser vibrometer during the calibration when they need it.</source>
        <translation>In Taratura, scegli il dispositivo, il sensore di riferimento e il piano di taratura, poi segui le istruzioni. I piani inclinati vengono caratterizzati con il vibrometro laser durante la taratura, quando serve.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>First characterise each plane the plan uses under Planes (the laser vibrometer along x′, y′, z′); then, under Calibrate, choose the device, the reference sensor and the plan, and follow the prompts.</source>
        <translation>Prima caratterizza in Piani ogni piano inclinato usato dal piano di taratura (il vibrometro laser lungo x′, y′, z′); poi, in Taratura, scegli il dispositivo, il sensore di riferimento e il piano di taratura, e segui le istruzioni.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>A calibration has been started: continue it from the list below.</source>
        <translation>Una taratura è stata avviata: riprendila dall’elenco qui sotto.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::LivePlots</name>
    <message>
        <location filename="../ui/src/live_plots.cpp" line="+49"/>
        <source>Time (ms)</source>
        <translation>Tempo (ms)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference (m/s²)</source>
        <translation>Riferimento (m/s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MEMS (LSB)</source>
        <translation>MEMS (LSB)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reference</source>
        <translation>Riferimento</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MEMS x</source>
        <translation>MEMS x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MEMS y</source>
        <translation>MEMS y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MEMS z</source>
        <translation>MEMS z</translation>
    </message>
    <message>
        <location line="+9"/>
        <location line="+6"/>
        <source>Frequency (Hz)</source>
        <translation>Frequenza (Hz)</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>MEMS (dB)</source>
        <translation>MEMS (dB)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>LSB·s²/m</source>
        <translation>LSB·s²/m</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>rejected</source>
        <translation>scartati</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::MainWindow</name>
    <message>
        <location filename="../ui/src/main_window.cpp" line="+76"/>
        <source>TriaxCal</source>
        <translation>TriaxCal</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Home</source>
        <translation>Home</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Calibrate</source>
        <translation>Taratura</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Results</source>
        <translation>Risultati</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference sensors</source>
        <translation>Sensori di riferimento</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Users</source>
        <translation>Utenti</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Devices and customers</source>
        <translation>Dispositivi e clienti</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Planes</source>
        <translation>Piani</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Review</source>
        <translation>Riesame</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uncertainty workbench</source>
        <translation>Calcolo dell’incertezza</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>&amp;Session</source>
        <translation>&amp;Sessione</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Change my &amp;password…</source>
        <translation>Cambia la mia &amp;password…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sign &amp;out</source>
        <translation>&amp;Disconnetti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>The language changes when the measurement running now has ended.</source>
        <translation>La lingua cambierà al termine della misura in corso.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The language changes when the workbench&apos;s evaluation has ended.</source>
        <translation>La lingua cambierà al termine del calcolo dell’incertezza in corso.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Operator&apos;s guide</source>
        <translation>Guida dell’&amp;operatore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&amp;Metrologist&apos;s guide</source>
        <translation>Guida del &amp;metrologo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Administrator&apos;s guide</source>
        <translation>Guida dell’&amp;amministratore</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>A&amp;bout TriaxCal</source>
        <translation>&amp;Informazioni su TriaxCal</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>About TriaxCal</source>
        <translation>Informazioni su TriaxCal</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&lt;h3&gt;TriaxCal %1&lt;/h3&gt;&lt;p&gt;Calibration of 3-axis accelerometers, above all low-cost digital MEMS, on a single-axis vibration exciter: inclined planes turn one vertical vibration into excitation of all three axes at once, and the main and transverse sensitivities are found with their GUM and Monte Carlo uncertainties.&lt;/p&gt;&lt;p&gt;The method is INRiM&apos;s (Istituto Nazionale di Ricerca Metrologica): Prato, Mazzoleni, Schiavi, ACTA IMEKO 9(5) 2020; Metrologia 57 (2020) 035013.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TriaxCal %1&lt;/h3&gt;&lt;p&gt;Taratura di accelerometri triassiali, soprattutto MEMS digitali a basso costo, su un eccitatore di vibrazioni monoassiale: i piani inclinati trasformano un’unica vibrazione verticale in un’eccitazione simultanea dei tre assi, e le sensibilità principali e trasversali vengono determinate con le loro incertezze secondo la GUM e con il metodo Monte Carlo.&lt;/p&gt;&lt;p&gt;Il metodo è quello dell’INRiM (Istituto Nazionale di Ricerca Metrologica): Prato, Mazzoleni, Schiavi, ACTA IMEKO 9(5) 2020; Metrologia 57 (2020) 035013.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Signed in as %1 (%2)</source>
        <translation>Accesso eseguito come %1 (%2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sign in first: you change your own password.</source>
        <translation>Accedi prima: puoi cambiare solo la tua password.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Your password was changed.</source>
        <translation>La tua password è stata cambiata.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>A plane characterisation is running: abort it before signing out.</source>
        <translation>Una caratterizzazione del piano è in corso: interrompila prima di disconnetterti.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>A calibration is running: pause or abort it before signing out.</source>
        <translation>Una taratura è in corso: mettila in pausa o interrompila prima di disconnetterti.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Aborting the plane characterisation; the window closes when the instruments have stopped.</source>
        <translation>Interruzione della caratterizzazione del piano in corso; la finestra si chiuderà quando gli strumenti si saranno fermati.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Pausing the calibration; the window closes when the point being measured is stored.</source>
        <translation>Messa in pausa della taratura in corso; la finestra si chiuderà quando il punto in corso di misura sarà registrato.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::MountingView</name>
    <message>
        <location filename="../ui/src/mounting_view.cpp" line="+24"/>
        <source>Mounting illustration</source>
        <translation>Illustrazione del montaggio</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Plane %1 tilted %2°, sensor at ω = %3°</source>
        <translation>Piano %1 inclinato di %2°, sensore a ω = %3°</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Side view, tilt α = %1°</source>
        <translation>Vista laterale, inclinazione α = %1°</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Top view of %1, rotation ω = %2°</source>
        <translation>Vista dall’alto del piano %1, rotazione ω = %2°</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::PasswordDialog</name>
    <message>
        <location filename="../ui/src/password_dialog.cpp" line="+19"/>
        <source>Change my password</source>
        <translation>Cambia la mia password</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The new password of %1 is used from the next sign-in and for every electronic signature: at least %2 characters, not the username.</source>
        <translation>La nuova password di %1 vale dal prossimo accesso e per ogni firma elettronica: almeno %2 caratteri, diversa dal nome utente.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&amp;Current password:</source>
        <translation>Password &amp;attuale:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;New password:</source>
        <translation>&amp;Nuova password:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Repeat it:</source>
        <translation>&amp;Ripetila:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>C&amp;hange</source>
        <translation>&amp;Cambia</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>The two new passwords differ.</source>
        <translation>Le due nuove password sono diverse.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::PlanEditor</name>
    <message>
        <location filename="../ui/src/plan_editor.cpp" line="+27"/>
        <source>%1 (α = %2°), ω = %3°</source>
        <translation>%1 (α = %2°), ω = %3°</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Positions and &amp;frequencies…</source>
        <translation>Posizioni e &amp;frequenze…</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>P&amp;ositions:</source>
        <translation>P&amp;osizioni:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Fre&amp;quencies (Hz):</source>
        <translation>Fre&amp;quenze (Hz):</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Name of the template</source>
        <translation>Nome del modello</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sa&amp;ve as template</source>
        <translation>Sal&amp;va come modello</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Delete this te&amp;mplate</source>
        <translation>Eli&amp;mina questo modello</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Not saved: %1</source>
        <translation>Non salvato: %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Not deleted: %1</source>
        <translation>Non eliminato: %1</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Full sweep: six planes, ω = 0° and 45°, 29 frequencies 5 Hz to 3150 Hz</source>
        <translation>Scansione in frequenza completa: sei piani, ω = 0° e 45°, 29 frequenze da 5 Hz a 3150 Hz</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Short sweep: six planes, ω = 0° and 45°, 10, 80, 630 and 2500 Hz</source>
        <translation>Scansione in frequenza ridotta: sei piani, ω = 0° e 45°, 10, 80, 630 e 2500 Hz</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The saved templates cannot be read: %1</source>
        <translation>Impossibile leggere i modelli salvati: %1</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>%1 points: %2 positions × %3 frequencies.</source>
        <translation>%1 punti: %2 posizioni × %3 frequenze.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>This plan cannot be measured: %1</source>
        <translation>Questo programma di misura non può essere eseguito: %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Saved as the template “%1”.</source>
        <translation>Salvato come modello “%1”.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::PlanePlots</name>
    <message>
        <location filename="../ui/src/plane_plots.cpp" line="+36"/>
        <source>Frequency (Hz)</source>
        <translation>Frequenza (Hz)</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Spurious amplitude (% of a_ref)</source>
        <translation>Ampiezza spuria (% di a_ref)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+76"/>
        <location line="+18"/>
        <source>Normalised spurious amplitudes</source>
        <translation>Ampiezze spurie normalizzate</translation>
    </message>
    <message>
        <location line="-91"/>
        <source>Spurious phase (°)</source>
        <translation>Fase spuria (°)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+87"/>
        <source>Spurious phases</source>
        <translation>Fasi spurie</translation>
    </message>
    <message>
        <location line="-76"/>
        <source>Export the &amp;amplitudes…</source>
        <translation>Esporta le &amp;ampiezze…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the p&amp;hases…</source>
        <translation>Esporta le &amp;fasi…</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Normalised spurious amplitudes: choose a plane</source>
        <translation>Ampiezze spurie normalizzate: scegli un piano</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Export the plot</source>
        <translation>Esporta il grafico</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>Immagine PNG (*.png);;Disegno SVG (*.svg);;Documento PDF (*.pdf)</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::PlanesPage</name>
    <message>
        <location filename="../ui/src/planes_page.cpp" line="+65"/>
        <source>Today</source>
        <translation>Oggi</translation>
    </message>
    <message numerus="yes">
        <location line="+0"/>
        <source>%n day(s)</source>
        <translation>
            <numerusform>%n giorno</numerusform>
            <numerusform>%n giorni</numerusform>
        </translation>
    </message>
    <message>
        <location line="+5"/>
        <source>No points</source>
        <translation>Nessun punto</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>%n frequencies, %1 Hz to %2 Hz</source>
        <translation>
            <numerusform>%n frequenza, da %1 Hz a %2 Hz</numerusform>
            <numerusform>%n frequenze, da %1 Hz a %2 Hz</numerusform>
        </translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&lt;h2&gt;Plane library&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Archivio dei piani&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Plane</source>
        <translation>Piano</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tilt</source>
        <translation>Inclinazione</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Current characterisation</source>
        <translation>Caratterizzazione attuale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Age</source>
        <translation>Età</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points</source>
        <translation>Punti</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Description</source>
        <translation>Descrizione</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No planes yet. On the simulated rig its six planes are entered when the first characterisation or calibration starts.</source>
        <translation>Non c’è ancora nessun piano. Con il banco simulato, i suoi sei piani vengono inseriti all’avvio della prima caratterizzazione o taratura.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>C&amp;haracterise the selected plane…</source>
        <translation>Caratterizza il &amp;piano selezionato…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Characterisations of the selected plane</source>
        <translation>Caratterizzazioni del piano selezionato</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Measured</source>
        <translation>Data di misura</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Frequencies</source>
        <translation>Frequenze</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Level</source>
        <translation>Livello</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Status</source>
        <translation>Stato</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reason for withdrawal</source>
        <translation>Motivo del ritiro</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Notes</source>
        <translation>Note</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>e.g. laser aimed at the wrong target</source>
        <translation>per es. laser puntato sul bersaglio sbagliato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Withdraw the selected characterisation</source>
        <translation>&amp;Ritira la caratterizzazione selezionata</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Reas&amp;on for withdrawal:</source>
        <translation>M&amp;otivo del ritiro:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Only a metrologist or an administrator can withdraw a characterisation.</source>
        <translation>Solo un metrologo o un amministratore può ritirare una caratterizzazione.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Show the current characterisation of:</source>
        <translation>Mostra la caratterizzazione attuale di:</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Library</source>
        <translation>&amp;Archivio</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Characterise</source>
        <translation>&amp;Caratterizza</translation>
    </message>
    <message>
        <location line="+132"/>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Never characterised</source>
        <translation>Mai caratterizzato</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 (%2°)</source>
        <translation>%1 (%2°)</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>%1 m/s²</source>
        <translation>%1 m/s²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Withdrawn</source>
        <translation>Ritirata</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Valid</source>
        <translation>Valida</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Enter the reason for the withdrawal; the history keeps it with the characterisation.</source>
        <translation>Inserisci il motivo del ritiro; viene conservato nel registro delle modifiche insieme alla caratterizzazione.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Characterisation withdrawn.</source>
        <translation>Caratterizzazione ritirata.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::ReferencesPage</name>
    <message>
        <location filename="../ui/src/references_page.cpp" line="+48"/>
        <source>No valid calibration</source>
        <translation>Nessuna taratura valida</translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>Past due by %n day(s)</source>
        <translation>
            <numerusform>Scaduta da %n giorno</numerusform>
            <numerusform>Scaduta da %n giorni</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Past due: due today</source>
        <translation>Scade oggi</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n day(s)</source>
        <translation>
            <numerusform>%n giorno</numerusform>
            <numerusform>%n giorni</numerusform>
        </translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Model</source>
        <translation>Modello</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Serial</source>
        <translation>Matricola</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Manufacturer</source>
        <translation>Costruttore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Active</source>
        <translation>Attivo</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+15"/>
        <source>Certificate</source>
        <translation>Certificato</translation>
    </message>
    <message>
        <location line="-15"/>
        <location line="+15"/>
        <source>Calibrated on</source>
        <translation>Data di taratura</translation>
    </message>
    <message>
        <location line="-15"/>
        <location line="+15"/>
        <source>Due on</source>
        <translation>Scadenza</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>Days left</source>
        <translation>Giorni rimanenti</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;New sensor</source>
        <translation>&amp;Nuovo sensore</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Edit selected</source>
        <translation>&amp;Modifica selezionato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Calibrations</source>
        <translation>&amp;Tarature</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Status</source>
        <translation>Stato</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Reason</source>
        <translation>Motivo</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Frequency (Hz)</source>
        <translation>Frequenza (Hz)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Sensitivity (V/(m/s²))</source>
        <translation>Sensibilità (V/(m/s²))</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phase (°)</source>
        <translation>Fase (°)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>U (%)</source>
        <translation>U (%)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>History of the selected sensor</source>
        <translation>Registro delle modifiche del sensore selezionato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>History of the selected calibration</source>
        <translation>Registro delle modifiche della taratura selezionata</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>&amp;Add sensor</source>
        <translation>&amp;Aggiungi sensore</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+26"/>
        <source>&amp;Model:</source>
        <translation>Mo&amp;dello:</translation>
    </message>
    <message>
        <location line="-25"/>
        <location line="+26"/>
        <source>&amp;Serial:</source>
        <translation>Matr&amp;icola:</translation>
    </message>
    <message>
        <location line="-25"/>
        <location line="+26"/>
        <source>Man&amp;ufacturer:</source>
        <translation>&amp;Costruttore:</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>A&amp;ctive (may be used in calibrations)</source>
        <translation>Atti&amp;vo (utilizzabile nelle tarature)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Save changes</source>
        <translation>&amp;Salva le modifiche</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Reason for the change:</source>
        <translation>Motivo della modi&amp;fica:</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Import reference table…</source>
        <translation>&amp;Importa tabella di taratura…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Add a calibration of the selected sensor from its certificate&apos;s table.</source>
        <translation>Aggiungi una taratura del sensore selezionato dalla tabella del suo certificato di taratura.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cer&amp;tificate number:</source>
        <translation>Numero di &amp;certificato:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Calibrated &amp;by:</source>
        <translation>Tarato &amp;da:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Withdraw selected calibration</source>
        <translation>&amp;Ritira la taratura selezionata</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Reas&amp;on for withdrawal:</source>
        <translation>M&amp;otivo del ritiro:</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Only a metrologist or an administrator can edit reference sensors; you are signed in as %1, so this page is read-only.</source>
        <translation>Solo un metrologo o un amministratore può modificare i sensori di riferimento; hai eseguito l’accesso come %1, quindi questa pagina è in sola lettura.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sign in as a metrologist or an administrator to edit reference sensors.</source>
        <translation>Accedi come metrologo o amministratore per modificare i sensori di riferimento.</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Yes</source>
        <translation>Sì</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No</source>
        <translation>No</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Select a sensor in the table.</source>
        <translation>Seleziona un sensore nella tabella.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sensor %1 %2</source>
        <translation>Sensore %1 %2</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Withdrawn</source>
        <translation>Ritirata</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Valid</source>
        <translation>Valida</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Enter the model of the sensor.</source>
        <translation>Inserisci il modello del sensore.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Enter the serial number of the sensor.</source>
        <translation>Inserisci la matricola (numero di serie) del sensore.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Reference sensor %1 %2 added.</source>
        <translation>Sensore di riferimento %1 %2 aggiunto.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Enter the reason for the change; the history keeps it.</source>
        <translation>Inserisci il motivo della modifica; viene conservato nel registro delle modifiche.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Reference sensor %1 %2 saved.</source>
        <translation>Sensore di riferimento %1 %2 salvato.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Import a reference table</source>
        <translation>Importa una tabella di taratura</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference tables (*.csv *.txt);;All files (*)</source>
        <translation>Tabelle di taratura (*.csv *.txt);;Tutti i file (*)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Only a metrologist or an administrator can add a calibration.</source>
        <translation>Solo un metrologo o un amministratore può aggiungere una taratura.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Select the sensor the table belongs to, then import it.</source>
        <translation>Seleziona il sensore a cui appartiene la tabella, poi importala.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The file is the table of %1 %2, but the selected sensor is %3 %4: select that sensor or choose the file of this one.</source>
        <translation>Il file contiene la tabella di %1 %2, ma il sensore selezionato è %3 %4: seleziona quel sensore oppure scegli il file di questo.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Enter the certificate number (or give the file a certificate= key), then import again.</source>
        <translation>Inserisci il numero di certificato (oppure aggiungi al file la chiave certificate=), poi importa di nuovo.</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Calibration %1 added, due on %2.</source>
        <translation>Taratura %1 aggiunta, con scadenza il %2.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Enter the reason for the withdrawal; the history keeps it.</source>
        <translation>Inserisci il motivo del ritiro; viene conservato nel registro delle modifiche.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Calibration withdrawn.</source>
        <translation>Taratura ritirata.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::ResultsComparisonTab</name>
    <message>
        <location filename="../ui/src/results_comparison_tab.cpp" line="+122"/>
        <source>Tick the earlier calibrations to compare with</source>
        <translation>Spunta le tarature precedenti con cui fare il confronto</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Main sensitivity (LSB per m/s²)</source>
        <translation>Sensibilità principale (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Earlier calibration</source>
        <translation>Taratura precedente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Element</source>
        <translation>Elemento</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S this</source>
        <translation>S attuale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>U this</source>
        <translation>U attuale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>S earlier</source>
        <translation>S precedente</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>U earlier</source>
        <translation>U precedente</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Difference</source>
        <translation>Differenza</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Difference (%)</source>
        <translation>Differenza (%)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>E_n</source>
        <translation>E_n</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Agrees (|E_n| ≤ 1)</source>
        <translation>Compatibile (|E_n| ≤ 1)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export the plot…</source>
        <translation>Esporta il grafico…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export the table as CSV…</source>
        <translation>Esporta la tabella in CSV…</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>No calibration to compare with: the device is not known.</source>
        <translation>Nessuna taratura con cui fare il confronto: il dispositivo non è noto.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Reading the other calibrations of this device…</source>
        <translation>Lettura delle altre tarature di questo dispositivo…</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Calibration %1, %2 (revision %3)</source>
        <translation>Taratura %1, %2 (revisione %3)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The other calibrations cannot be read: %1</source>
        <translation>Impossibile leggere le altre tarature: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No other calibration of this device has results.</source>
        <translation>Nessun’altra taratura di questo dispositivo ha risultati.</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>%n other calibration(s) of this device have results: tick those to compare with.</source>
        <translation>
            <numerusform>%n altra taratura di questo dispositivo ha risultati: spuntala per fare il confronto.</numerusform>
            <numerusform>Altre %n tarature di questo dispositivo hanno risultati: spunta quelle con cui fare il confronto.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Sxx</source>
        <translation>Sxx</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Syy</source>
        <translation>Syy</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Szz</source>
        <translation>Szz</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1, this calibration</source>
        <translation>%1, questa taratura</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1, calibration %2</source>
        <translation>%1, taratura %2</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>yes</source>
        <translation>sì</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no uncertainty</source>
        <translation>incertezza non disponibile</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::ResultsGumMcTab</name>
    <message>
        <location filename="../ui/src/results_gum_mc_tab.cpp" line="+48"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Element</source>
        <translation>Elemento</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Valore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>u GUM</source>
        <translation>u GUM</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>u Monte Carlo</source>
        <translation>u Monte Carlo</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+8"/>
        <source>u Monte Carlo / u GUM</source>
        <translation>u Monte Carlo / u GUM</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>U</source>
        <translation>U</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Effective degrees of freedom</source>
        <translation>Gradi di libertà effettivi</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GUM interval low</source>
        <translation>Intervallo GUM, estremo inferiore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>GUM interval high</source>
        <translation>Intervallo GUM, estremo superiore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Monte Carlo interval low</source>
        <translation>Intervallo Monte Carlo, estremo inferiore</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Monte Carlo interval high</source>
        <translation>Intervallo Monte Carlo, estremo superiore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shortest interval low</source>
        <translation>Intervallo più breve, estremo inferiore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shortest interval high</source>
        <translation>Intervallo più breve, estremo superiore</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GUM validated</source>
        <translation>GUM validato</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>d low</source>
        <translation>d inferiore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>d high</source>
        <translation>d superiore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tolerance δ</source>
        <translation>Tolleranza δ</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Export the plot…</source>
        <translation>Esporta il grafico…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export the table as CSV…</source>
        <translation>Esporta la tabella in CSV…</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>not run</source>
        <translation>non eseguito</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>yes</source>
        <translation>sì</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>no</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::ResultsPage</name>
    <message>
        <location filename="../ui/src/results_page.cpp" line="+52"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;No calibration chosen yet.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Nessuna taratura ancora selezionata.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/src/results_export.cpp" line="+105"/>
        <source>Frequency (Hz)</source>
        <translation>Frequenza (Hz)</translation>
    </message>
    <message>
        <location filename="../ui/src/results_page.cpp" line="+13"/>
        <source>Main sensitivity (LSB per m/s²)</source>
        <translation>Sensibilità principale (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Maximum transverse sensitivity (%)</source>
        <translation>Sensibilità trasversale massima (%)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export the main sensitivities…</source>
        <translation>Esporta le sensibilità principali…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the transverse sensitivities…</source>
        <translation>Esporta le sensibilità trasversali…</translation>
    </message>
    <message>
        <location line="+405"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>Immagine PNG (*.png);;Disegno SVG (*.svg);;Documento PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="-397"/>
        <source>&amp;Sensitivities</source>
        <translation>&amp;Sensibilità</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+241"/>
        <source>Sxx</source>
        <translation>Sxx</translation>
    </message>
    <message>
        <location line="-240"/>
        <source>U(Sxx)</source>
        <translation>U(Sxx)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+239"/>
        <source>Syy</source>
        <translation>Syy</translation>
    </message>
    <message>
        <location line="-238"/>
        <source>U(Syy)</source>
        <translation>U(Syy)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+237"/>
        <source>Szz</source>
        <translation>Szz</translation>
    </message>
    <message>
        <location line="-236"/>
        <source>U(Szz)</source>
        <translation>U(Szz)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max transverse x (%)</source>
        <translation>trasversale max x (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max transverse y (%)</source>
        <translation>trasversale max y (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max transverse z (%)</source>
        <translation>trasversale max z (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sxy</source>
        <translation>Sxy</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sxz</source>
        <translation>Sxz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Syx</source>
        <translation>Syx</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Syz</source>
        <translation>Syz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Szx</source>
        <translation>Szx</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Szy</source>
        <translation>Szy</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u(Sxx) GUM</source>
        <translation>u(Sxx) GUM</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u(Sxx) Monte Carlo</source>
        <translation>u(Sxx) Monte Carlo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GUM validated</source>
        <translation>GUM validato</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Export the table as CSV…</source>
        <translation>Esporta la tabella in CSV…</translation>
    </message>
    <message>
        <location line="+370"/>
        <source>CSV table (*.csv)</source>
        <translation>Tabella CSV (*.csv)</translation>
    </message>
    <message>
        <location line="-366"/>
        <source>Export the result file…</source>
        <translation>Esporta il file dei risultati…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Result file (*.json)</source>
        <translation>File dei risultati (*.json)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Matrix</source>
        <translation>&amp;Matrice</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Frequency:</source>
        <translation>&amp;Frequenza:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Element:</source>
        <translation>&amp;Elemento:</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Input</source>
        <translation>Grandezza d’ingresso</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Valore</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>u</source>
        <translation>u</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>c</source>
        <translation>c</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Contribution</source>
        <translation>Contributo</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Share (%)</source>
        <translation>Quota (%)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Export the budget as CSV…</source>
        <translation>Esporta il bilancio di incertezza in CSV…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Budget</source>
        <translation>&amp;Bilancio di incertezza</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Apparent per position</source>
        <translation>Sensibilità &amp;apparente per posizione</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;GUM and Monte Carlo</source>
        <translation>&amp;GUM e Monte Carlo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Comparison</source>
        <translation>&amp;Confronto</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;Calibration %1, %2 of %3 frequencies evaluated, model %4.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Taratura %1, %2 frequenze elaborate su %3, modello di correzione %4.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;The results cannot be read: %1&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Impossibile leggere i risultati: %1&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;This calibration has not been evaluated yet.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Questa taratura non è ancora stata elaborata.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;Calibration %1, revision %2.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Taratura %1, revisione %2.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Main sensitivity (%1)</source>
        <translation>Sensibilità principale (%1)</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>not run</source>
        <translation>non eseguito</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>yes</source>
        <translation>sì</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Largest contributions to u(%1) at %2</source>
        <translation>Contributi maggiori a u(%1) a %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|c·u| (LSB per m/s²)</source>
        <translation>|c·u| (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+75"/>
        <source>Export</source>
        <translation>Esporta</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;p&gt;&lt;b&gt;Export failed:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Esportazione non riuscita:&lt;/b&gt; %1&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::ResultsPositionsTab</name>
    <message>
        <location filename="../ui/src/results_positions_tab.cpp" line="+82"/>
        <source>Apparent sensitivity |o_k|/|A_k| of each MEMS axis at each position. Only the axis with the largest acceleration (the main axis) is meaningful: the others divide by a small |A_k|.</source>
        <translation>Sensibilità apparente |o_k|/|A_k| di ciascun asse del MEMS in ciascuna posizione. Solo l’asse con l’accelerazione maggiore (l’asse principale) è significativo: per gli altri si divide per un |A_k| piccolo.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>f (Hz)</source>
        <translation>f (Hz)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Position</source>
        <translation>Posizione</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Plane</source>
        <translation>Piano</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Tilt α (°)</source>
        <translation>Inclinazione α (°)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rotation ω (°)</source>
        <translation>Rotazione ω (°)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Main axis</source>
        <translation>Asse principale</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>|Ax|/a_ref</source>
        <translation>|Ax|/a_ref</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>|Ay|/a_ref</source>
        <translation>|Ay|/a_ref</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>|Az|/a_ref</source>
        <translation>|Az|/a_ref</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Apparent Sx (LSB per m/s²)</source>
        <translation>Sx apparente (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Apparent Sy (LSB per m/s²)</source>
        <translation>Sy apparente (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Apparent Sz (LSB per m/s²)</source>
        <translation>Sz apparente (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Apparent sensitivity of the main axis (LSB per m/s²)</source>
        <translation>Sensibilità apparente dell’asse principale (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export the plot…</source>
        <translation>Esporta il grafico…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export the table as CSV…</source>
        <translation>Esporta la tabella in CSV…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>unknown</source>
        <translation>non disponibile</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::ReviewPage</name>
    <message>
        <location filename="../ui/src/review_page.cpp" line="+54"/>
        <source>Draft of certificate %1, for review: not valid until issued.</source>
        <translation>Bozza del certificato %1, da riesaminare: non è valida finché non viene emessa.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Certificate %1, issued %2.</source>
        <translation>Certificato %1, emesso il %2.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Not ready</source>
        <translation>Non pronta</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Awaiting the operator&apos;s signature</source>
        <translation>In attesa della firma dell’operatore</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Awaiting review</source>
        <translation>In attesa di riesame</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Awaiting approval</source>
        <translation>In attesa di approvazione</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Approved</source>
        <translation>Approvata</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Issued</source>
        <translation>Certificato emesso</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&lt;h2&gt;Review&lt;/h2&gt;&lt;p&gt;Completed calibrations&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Riesame&lt;/h2&gt;&lt;p&gt;Tarature completate&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Calibration</source>
        <translation>Taratura</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stage</source>
        <translation>Fase</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Verify a certificate file…</source>
        <translation>&amp;Verifica un file di certificato…</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Certificate</source>
        <translation>Certificato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Issue certificate</source>
        <translation>&amp;Emetti il certificato</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save P&amp;DF and DCC…</source>
        <translation>Salva P&amp;DF e DCC…</translation>
    </message>
    <message>
        <location line="+123"/>
        <source>The calibrations cannot be read: %1</source>
        <translation>Impossibile leggere le tarature: %1</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+71"/>
        <source>%1, finished %2</source>
        <translation>%1, terminata il %2</translation>
    </message>
    <message>
        <location line="-67"/>
        <source>Cannot be read</source>
        <translation>Non leggibile</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>&lt;h3&gt;No calibration chosen&lt;/h3&gt;&lt;p&gt;Choose a completed calibration to review it and issue its certificate.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Nessuna taratura selezionata&lt;/h3&gt;&lt;p&gt;Scegli una taratura completata per riesaminarla ed emetterne il certificato.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Choose a calibration to see its certificate.</source>
        <translation>Scegli una taratura per vederne il certificato.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stage: &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>Fase: &lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Certificate %1. %2</source>
        <translation>Certificato %1. %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;h3&gt;Calibration %1&lt;/h3&gt;&lt;p&gt;%2&lt;/p&gt;&lt;p&gt;%3&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Taratura %1&lt;/h3&gt;&lt;p&gt;%2&lt;/p&gt;&lt;p&gt;%3&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Only a metrologist issues a certificate.</source>
        <translation>Solo un metrologo può emettere un certificato.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Signs the PDF and the DCC with the laboratory&apos;s key and issues them</source>
        <translation>Firma il PDF e il DCC con la chiave del laboratorio e li emette</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Preparing the draft&apos;s PDF…</source>
        <translation>Preparazione del PDF della bozza…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Reading the issued certificate…</source>
        <translation>Lettura del certificato emesso…</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Preparing the reissue…</source>
        <translation>Preparazione della riemissione…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Preparing the draft…</source>
        <translation>Preparazione della bozza…</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Draft of certificate %1 prepared: it awaits the signatures.</source>
        <translation>Bozza del certificato %1 preparata: è in attesa delle firme.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Issuing the certificate: signing the PDF and the DCC…</source>
        <translation>Emissione del certificato: firma del PDF e del DCC…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Certificate %1 issued: save its PDF and DCC to send them.</source>
        <translation>Certificato %1 emesso: salvane il PDF e il DCC per inviarli.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Saving the certificate…</source>
        <translation>Salvataggio del certificato…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Saved %1.pdf and %1.xml in %2.</source>
        <translation>%1.pdf e %1.xml salvati in %2.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Checking %1…</source>
        <translation>Verifica di %1…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Checking the certificate file…</source>
        <translation>Verifica del file del certificato…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 cannot be checked: %2</source>
        <translation>Impossibile verificare %1: %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 is NOT intact (certificate %2): %3</source>
        <translation>%1 NON è integro (certificato %2): %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is intact, but certificate %2 was superseded by %3: use that one.</source>
        <translation>%1 è integro, ma il certificato %2 è stato sostituito dal %3: usa quest’ultimo.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 is intact: certificate %2, issued %3, signed by %4.</source>
        <translation>%1 è integro: certificato %2, emesso il %3, firmato da %4.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>It was signed with a key the laboratory has since replaced.</source>
        <translation>È stato firmato con una chiave che il laboratorio ha poi sostituito.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save the certificate&apos;s PDF and DCC in</source>
        <translation>Salva il PDF e il DCC del certificato in</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Verify a certificate file</source>
        <translation>Verifica un file di certificato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Certificates (*.pdf *.xml);;All files (*)</source>
        <translation>Certificati (*.pdf *.xml);;Tutti i file (*)</translation>
    </message>
    <message>
        <location line="-329"/>
        <source>The certificate cannot be shown: %1</source>
        <translation>Impossibile mostrare il certificato: %1</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::ReviewSignaturesPanel</name>
    <message>
        <location filename="../ui/src/review_signatures.cpp" line="+29"/>
        <source>Performed</source>
        <translation>Eseguita</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reviewed</source>
        <translation>Riesaminata</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Approved</source>
        <translation>Approvata</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>I performed this calibration.</source>
        <translation>Ho eseguito questa taratura.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>I reviewed this calibration and its certificate draft.</source>
        <translation>Ho riesaminato questa taratura e la bozza del suo certificato.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>I approve this certificate.</source>
        <translation>Approvo questo certificato.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 UTC</source>
        <translation>%1 UTC</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Electronic signatures</source>
        <translation>Firme elettroniche</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Optional</source>
        <translation>Facoltativo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Sign</source>
        <translation>&amp;Firma</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Pass&amp;word:</source>
        <translation>Pass&amp;word:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>C&amp;omment:</source>
        <translation>C&amp;ommento:</translation>
    </message>
    <message>
        <location line="+32"/>
        <location line="+20"/>
        <source>Not signed</source>
        <translation>Non firmato</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Signed before the issue</source>
        <translation>Firmato prima dell’emissione</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Awaiting this signature</source>
        <translation>In attesa di questa firma</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Signed by %1 (%2), %3</source>
        <translation>Firmato da %1 (%2), %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>: “%1”</source>
        <translation>: “%1”</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Choose a calibration to see its signatures.</source>
        <translation>Scegli una taratura per vederne le firme.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No signature can be given yet: %1</source>
        <translation>Non è ancora possibile apporre alcuna firma: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The certificate is issued. A correction is a reissue: prepare it above.</source>
        <translation>Il certificato è stato emesso. Per correggerlo occorre una riemissione: preparala qui sopra.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All three signatures are recorded: a metrologist can issue the certificate.</source>
        <translation>Tutte e tre le firme sono registrate: un metrologo può emettere il certificato.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;b&gt;%1&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sign in to sign.</source>
        <translation>Accedi per firmare.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Signing as %1 (%2). Your password confirms this electronic signature; your name, role and the date and time are recorded with it.</source>
        <translation>Firmi come %1 (%2). La tua password conferma questa firma elettronica; insieme a essa vengono registrati il tuo nome, il tuo ruolo, la data e l’ora.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Only the operator who performed this calibration signs that it was performed.</source>
        <translation>Solo l’operatore che ha eseguito questa taratura può firmarne l’esecuzione.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Only a metrologist reviews and approves a calibration.</source>
        <translation>Solo un metrologo può riesaminare e approvare una taratura.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Type your password to sign.</source>
        <translation>Digita la tua password per firmare.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Checking the password…</source>
        <translation>Verifica della password…</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Wrong password: the signature was not recorded.</source>
        <translation>Password errata: la firma non è stata registrata.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Signature recorded: %1 (%2), %3, “%4”</source>
        <translation>Firma registrata: %1 (%2), %3, “%4”</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::SettingsPage</name>
    <message>
        <location filename="../ui/src/settings_page.cpp" line="+37"/>
        <source>Exciter and amplifier</source>
        <translation>Eccitatore e amplificatore</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DAQ (reference and vibrometer channels)</source>
        <translation>DAQ (canali del riferimento e del vibrometro)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Laser vibrometer</source>
        <translation>Vibrometro laser</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MEMS board</source>
        <translation>Scheda MEMS</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Planes and mounting</source>
        <translation>Piani e montaggio</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&lt;h2&gt;Settings&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Impostazioni&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>General</source>
        <translation>Generali</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Offer the &amp;short sweep (4 frequencies) first</source>
        <translation>Proponi come prima scelta la scansione in frequenza &amp;ridotta (4 frequenze)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>LSB/(m/s²)</source>
        <translation>LSB/(m/s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LSB/g (g = 9.80665 m/s²)</source>
        <translation>LSB/g (g = 9,80665 m/s²)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Language:</source>
        <translation>&amp;Lingua:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sensitivity &amp;unit:</source>
        <translation>&amp;Unità di sensibilità:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Bench</source>
        <translation>Banco di misura</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Instrument</source>
        <translation>Strumento</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Driver</source>
        <translation>Driver</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>What it is</source>
        <translation>Descrizione</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Serial &amp;port of the MEMS board (TXB/1):</source>
        <translation>&amp;Porta seriale della scheda MEMS (TXB/1):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Baud rate:</source>
        <translation>Velocità in &amp;baud:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sa&amp;ve the bench</source>
        <translation>&amp;Salva il banco di misura</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Look for serial ports again</source>
        <translation>&amp;Cerca di nuovo le porte seriali</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Saved. New calibrations use this bench; sessions already started keep the bench they were started on.</source>
        <translation>Salvato. Le nuove tarature useranno questo banco di misura; le sessioni già avviate mantengono il banco con cui sono state avviate.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not saved: %1</source>
        <translation>Non salvato: %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 (configured, not present now)</source>
        <translation>%1 (configurata, al momento non presente)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No serial port found: type one, e.g. /dev/ttyACM0</source>
        <translation>Nessuna porta seriale trovata: digitane una, per es. /dev/ttyACM0</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Only a metrologist or an administrator changes the laboratory&apos;s bench.</source>
        <translation>Solo un metrologo o un amministratore può modificare il banco di misura del laboratorio.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::SignInPage</name>
    <message>
        <location filename="../ui/src/sign_in_page.cpp" line="+20"/>
        <source>Sign in to TriaxCal</source>
        <translation>Accedi a TriaxCal</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&amp;Username:</source>
        <translation>Nome &amp;utente:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Sign in</source>
        <translation>&amp;Accedi</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Checking the password…</source>
        <translation>Verifica della password…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Enter your username.</source>
        <translation>Inserisci il tuo nome utente.</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Wrong username or password.</source>
        <translation>Nome utente o password errati.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::UsersPage</name>
    <message>
        <location filename="../ui/src/users_page.cpp" line="+35"/>
        <source>Operator</source>
        <translation>Operatore</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Metrologist</source>
        <translation>Metrologo</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Administrator</source>
        <translation>Amministratore</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Yes</source>
        <translation>Sì</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>No</source>
        <translation>No</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Until %1</source>
        <translation>Fino alle %1</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Username</source>
        <translation>Nome utente</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Full name</source>
        <translation>Nome completo</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Role</source>
        <translation>Ruolo</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Active</source>
        <translation>Attivo</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Locked</source>
        <translation>Bloccato</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>&amp;New user</source>
        <translation>&amp;Nuovo utente</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Edit selected</source>
        <translation>&amp;Modifica selezionato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Reset password</source>
        <translation>&amp;Reimposta password</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>History of the selected user</source>
        <translation>Registro delle modifiche dell’utente selezionato</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>&amp;Create user</source>
        <translation>Cre&amp;a utente</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Username:</source>
        <translation>Nome &amp;utente:</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+24"/>
        <source>&amp;Full name:</source>
        <translation>Nome &amp;completo:</translation>
    </message>
    <message>
        <location line="-23"/>
        <location line="+24"/>
        <source>R&amp;ole:</source>
        <translation>Ru&amp;olo:</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+46"/>
        <source>Repea&amp;t password:</source>
        <translation>Ripe&amp;ti la password:</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>&amp;Active (may sign in)</source>
        <translation>Att&amp;ivo (può accedere)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save changes</source>
        <translation>&amp;Salva le modifiche</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&amp;Current password:</source>
        <translation>Password &amp;attuale:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Set &amp;password</source>
        <translation>Imposta la &amp;password</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;New password:</source>
        <translation>N&amp;uova password:</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Only an administrator can manage users. You are signed in as %1, with the role %2.</source>
        <translation>Solo un amministratore può gestire gli utenti. Hai eseguito l’accesso come %1, con il ruolo %2.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sign in as an administrator to manage users.</source>
        <translation>Accedi come amministratore per gestire gli utenti.</translation>
    </message>
    <message>
        <location line="+49"/>
        <location line="+1"/>
        <source>Select a user in the table.</source>
        <translation>Seleziona un utente nella tabella.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>User %1</source>
        <translation>Utente %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Change your own password.</source>
        <translation>Cambia la tua password.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set a new password for %1; it also unlocks the account.</source>
        <translation>Imposta una nuova password per %1; l’account viene anche sbloccato.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Hashing the password…</source>
        <translation>Calcolo dell’hash della password…</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Enter a username.</source>
        <translation>Inserisci un nome utente.</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+62"/>
        <source>The two passwords differ.</source>
        <translation>Le due password non coincidono.</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>User %1 created.</source>
        <translation>Utente %1 creato.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>User %1 saved.</source>
        <translation>Utente %1 salvato.</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Password of %1 set.</source>
        <translation>Password di %1 impostata.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::WorkbenchBudgetTab</name>
    <message>
        <location filename="../ui/src/workbench_budget.cpp" line="+37"/>
        <source>Reference sensitivity S_ref</source>
        <translation>Sensibilità del riferimento S_ref</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The reference sensor&apos;s sensitivity from its certificate (normal); the model uses ratios, so any unit.</source>
        <translation>Sensibilità del sensore di riferimento riportata nel suo certificato (normale); il modello usa rapporti, quindi l’unità di misura è indifferente.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Reference expanded uncertainty</source>
        <translation>Incertezza estesa del riferimento</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U of S_ref relative to it, as its certificate states.</source>
        <translation>U relativa di S_ref, come riportata nel suo certificato.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reference coverage factor k</source>
        <translation>Fattore di copertura k del riferimento</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The coverage factor of that U: u(S_ref) = U/k.</source>
        <translation>Fattore di copertura di tale U: u(S_ref) = U/k.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>DAQ gain half-width</source>
        <translation>Semiampiezza del guadagno del DAQ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The DAQ&apos;s voltage ratio between its channels, rectangular ± this.</source>
        <translation>Rapporto di tensione tra i canali del DAQ, rettangolare ± questo valore.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Tilt α half-width</source>
        <translation>Semiampiezza dell’inclinazione α</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Each inclined plane&apos;s tilt, rectangular ± this.</source>
        <translation>Inclinazione di ciascun piano inclinato, rettangolare ± questo valore.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rotation ω half-width</source>
        <translation>Semiampiezza della rotazione ω</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The sensor&apos;s rotation on the plane, rectangular ± this.</source>
        <translation>Rotazione del sensore sul piano, rettangolare ± questo valore.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Spurious amplitude half-width</source>
        <translation>Semiampiezza delle ampiezze spurie</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Spurious amplitudes X, Y, Z when the plane&apos;s characterisation states no uncertainty, rectangular ± this (the paper: 0.0025 m/s²).</source>
        <translation>Ampiezze spurie X, Y, Z quando la caratterizzazione del piano non ne indica l’incertezza, rettangolare ± questo valore (nell’articolo: 0,0025 m/s²).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Spurious phase uncertainty</source>
        <translation>Incertezza delle fasi spurie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard uncertainty of the spurious phases φx′, φy′, φz′ when the characterisation states none (normal; the paper: 2°).</source>
        <translation>Incertezza tipo delle fasi spurie φx′, φy′, φz′ quando la caratterizzazione non la indica (normale; nell’articolo: 2°).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Spurious phase degrees of freedom</source>
        <translation>Gradi di libertà delle fasi spurie</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Degrees of freedom of that uncertainty (five repeats: 4).</source>
        <translation>Gradi di libertà di tale incertezza (cinque ripetizioni: 4).</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&lt;p&gt;The uncertainty budget every new calibration starts from (METHOD.md §6). A calibration keeps the defaults in force when it is set up: a change here applies to calibrations set up from now on, never to one already measured.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Il bilancio di incertezza da cui parte ogni nuova taratura (METHOD.md §6). Una taratura mantiene i valori predefiniti in vigore quando viene impostata: una modifica qui si applica alle tarature impostate da ora in poi, mai a una già misurata.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Only a metrologist changes the calibration budget defaults: they are shown read-only.</source>
        <translation>Solo un metrologo può modificare i valori predefiniti del bilancio di taratura: sono mostrati in sola lettura.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Budget defaults</source>
        <translation>Valori predefiniti del bilancio</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>THD²/2: fundamental against total RMS</source>
        <translation>THD²/2: fondamentale rispetto al valore efficace totale</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>THD: a bound that covers nonlinearity</source>
        <translation>THD: un limite che copre la non linearità</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Harmonic distortion:</source>
        <translation>Distorsione armonica:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>How THD enters the budget, as a relative rectangular half-width on the outputs over a_ref: THD²/2 (the sine fits return the fundamentals), or THD itself (conservative).</source>
        <translation>Come la THD entra nel bilancio, quale semiampiezza rettangolare relativa sulle uscite rapportate ad a_ref: THD²/2 (i fit sinusoidali restituiscono le fondamentali) oppure la THD stessa (scelta cautelativa).</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Required: why the budget changes</source>
        <translation>Obbligatorio: perché il bilancio viene modificato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the &amp;defaults</source>
        <translation>&amp;Salva i valori</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Reason for the change:</source>
        <translation>&amp;Motivo della modifica:</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>The budget defaults cannot be read: %1</source>
        <translation>Impossibile leggere i valori predefiniti del bilancio: %1</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Not saved: sign in as a metrologist to change the defaults.</source>
        <translation>Non salvato: accedi come metrologo per modificare i valori predefiniti.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Not saved: %1</source>
        <translation>Non salvato: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Saved. The new defaults apply to calibrations set up from now on; calibrations already set up keep the budget they were set up with.</source>
        <translation>Salvato. I nuovi valori predefiniti si applicano alle tarature impostate da ora in poi; le tarature già impostate mantengono il bilancio con cui sono state impostate.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::WorkbenchEditor</name>
    <message>
        <location filename="../ui/src/workbench_editor.cpp" line="+59"/>
        <source>Optional: what the model is for</source>
        <translation>Facoltativo: a che cosa serve il modello</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Titl&amp;e:</source>
        <translation>&amp;Titolo:</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Y = X1 + X2 * cos(phi)</source>
        <translation>Y = X1 + X2 * cos(phi)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;b&gt;O&amp;utputs&lt;/b&gt;, one a line: &lt;tt&gt;NAME = expression&lt;/tt&gt; (muParser: + − * / ^, sqrt, exp, ln, log10, sin, cos, tan, hypot, pi, …)</source>
        <translation>&lt;b&gt;Grandezze di &amp;uscita&lt;/b&gt;, una per riga: &lt;tt&gt;NOME = espressione&lt;/tt&gt; (muParser: + − * / ^, sqrt, exp, ln, log10, sin, cos, tan, hypot, pi, …)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Click a problem to go to it</source>
        <translation>Fai clic su un problema per raggiungerlo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Adaptive (JCGM 101 §7.9)</source>
        <translation>A&amp;dattivo (JCGM 101 §7.9)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Significant digits of u and of the interval that must be stable (adaptive), and of the GUM validation&apos;s tolerance</source>
        <translation>Cifre significative di u e dell’intervallo che devono risultare stabili (adattivo) e della tolleranza della validazione GUM</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Adaptive: stop without converging beyond this many trials</source>
        <translation>Adattivo: numero di prove oltre il quale arrestarsi senza convergenza</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>GUM &amp;higher-order terms (JCGM 100 §5.1.2)</source>
        <translation>Termini GUM di &amp;ordine superiore (JCGM 100 §5.1.2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Adds the second-order terms of the Taylor series for a non-linear model (uncorrelated inputs)</source>
        <translation>Aggiunge i termini del secondo ordine della serie di Taylor per un modello non lineare (grandezze d’ingresso non correlate)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Co&amp;verage probability:</source>
        <translation>Pro&amp;babilità di copertura:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Monte Carlo &amp;trials:</source>
        <translation>Prove Monte &amp;Carlo:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>See&amp;d:</source>
        <translation>Se&amp;me:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Si&amp;gnificant digits:</source>
        <translation>Ci&amp;fre significative:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive: ma&amp;ximum trials:</source>
        <translation>Adattivo: &amp;numero massimo di prove:</translation>
    </message>
    <message>
        <location line="+102"/>
        <source>line %1 has no &apos;=&apos;: write each output as NAME = expression</source>
        <translation>la riga %1 non contiene &apos;=&apos;: scrivi ogni grandezza di uscita come NOME = espressione</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>type the seed as a whole number, e.g. 1</source>
        <translation>digita il seme come numero intero, per es. 1</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>No problems: the model can run.</source>
        <translation>Nessun problema: il modello può essere eseguito.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::WorkbenchInputs</name>
    <message>
        <location filename="../ui/src/workbench_inputs.cpp" line="+87"/>
        <source>Name</source>
        <translation>Nome</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Distribution</source>
        <translation>Distribuzione</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parameters</source>
        <translation>Parametri</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dof (empty: ∞)</source>
        <translation>g.d.l. (vuoto: ∞)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Expectation</source>
        <translation>Valore atteso</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Standard uncertainty</source>
        <translation>Incertezza tipo</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Degrees of freedom of the input&apos;s standard uncertainty for the GUM framework; leave empty for ∞ (known exactly).</source>
        <translation>Gradi di libertà dell’incertezza tipo della grandezza d’ingresso per il metodo GUM; lascia vuoto per ∞ (nota esattamente).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add &amp;input</source>
        <translation>Aggiungi grandezza d’&amp;ingresso</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add &amp;missing inputs</source>
        <translation>Aggiungi &amp;grandezze mancanti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adds the names the expressions use that are not inputs yet</source>
        <translation>Aggiunge i nomi usati nelle espressioni che non sono ancora grandezze d’ingresso</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove i&amp;nput</source>
        <translation>&amp;Rimuovi grandezza d’ingresso</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Input</source>
        <translation>Grandezza d’ingresso</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Correlation coefficient r</source>
        <translation>Coefficiente di correlazione r</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Add corre&amp;lation</source>
        <translation>Aggiungi correla&amp;zione</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove correlation</source>
        <translation>Rimuovi correlazione</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;b&gt;Inputs&lt;/b&gt;</source>
        <translation>&lt;b&gt;Grandezze d’ingresso&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Correlations&lt;/b&gt; (between normal inputs for Monte Carlo)</source>
        <translation>&lt;b&gt;Correlazioni&lt;/b&gt; (tra grandezze d’ingresso normali, per il metodo Monte Carlo)</translation>
    </message>
    <message>
        <location line="+179"/>
        <source>Type a number for each parameter.</source>
        <translation>Digita un numero per ogni parametro.</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>&apos;%1&apos; is not a number: type the %2 as a number (e.g. 0.5 or 1e-3)</source>
        <translation>&apos;%1&apos; non è un numero: il parametro %2 va digitato come numero (per es. 0.5 o 1e-3)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&apos;%1&apos; is not a number: type the degrees of freedom, or leave the cell empty for ∞</source>
        <translation>&apos;%1&apos; non è un numero: digita i gradi di libertà, oppure lascia vuota la cella per ∞</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&apos;%1&apos; is not a number: type r between −1 and 1</source>
        <translation>&apos;%1&apos; non è un numero: digita r tra −1 e 1</translation>
    </message>
    <message>
        <location filename="../ui/src/workbench_distributions.cpp" line="+86"/>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>sd</source>
        <translation>scarto tipo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>low</source>
        <translation>limite inf.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>high</source>
        <translation>limite sup.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>β</source>
        <translation>β</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>half-width</source>
        <translation>semiampiezza</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>d</source>
        <translation>d</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>scale</source>
        <translation>scala</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ν</source>
        <translation>ν</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>shape</source>
        <translation>forma</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>value</source>
        <translation>valore</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Known exactly: a value without uncertainty</source>
        <translation>Nota esattamente: un valore privo di incertezza</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gaussian: mean and standard deviation (JCGM 101 §6.4.7)</source>
        <translation>Gaussiana: media e scarto tipo (JCGM 101 §6.4.7)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Uniform between its limits (JCGM 101 §6.4.2)</source>
        <translation>Uniforme (rettangolare) tra i suoi limiti (JCGM 101 §6.4.2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Trapezoid between its limits, β the ratio of its top to its base (JCGM 101 §6.4.4)</source>
        <translation>Trapezoidale tra i suoi limiti, β il rapporto tra base minore e base maggiore (JCGM 101 §6.4.4)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Rectangular whose half-width is itself known within ±d (JCGM 101 §6.4.3)</source>
        <translation>Rettangolare con semiampiezza nota a sua volta entro ±d (JCGM 101 §6.4.3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Symmetric triangle between its limits (JCGM 101 §6.4.5)</source>
        <translation>Triangolare simmetrica tra i suoi limiti (JCGM 101 §6.4.5)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>U-shaped, e.g. a sinusoidal quantity (JCGM 101 §6.4.6)</source>
        <translation>Ad arcoseno (a U), per es. una grandezza sinusoidale (JCGM 101 §6.4.6)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Scaled and shifted t: a mean of repeated readings (JCGM 101 §6.4.9)</source>
        <translation>t di Student scalata e traslata: media di letture ripetute (JCGM 101 §6.4.9)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exponential of the given mean (JCGM 101 §6.4.10)</source>
        <translation>Esponenziale di media assegnata (JCGM 101 §6.4.10)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gamma of the given shape and scale (JCGM 101 §6.4.11)</source>
        <translation>Gamma di forma e scala assegnate (JCGM 101 §6.4.11)</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::WorkbenchPage</name>
    <message>
        <location filename="../ui/src/workbench_page.cpp" line="+69"/>
        <source>&lt;h2&gt;Uncertainty workbench&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Calcolo dell’incertezza&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Open model…</source>
        <translation>&amp;Apri modello…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save model…</source>
        <translation>&amp;Salva modello…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export &amp;PDF…</source>
        <translation>Esporta &amp;PDF…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Run</source>
        <translation>&amp;Esegui</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GUM framework and Monte Carlo on the model shown</source>
        <translation>Metodo GUM e metodo Monte Carlo applicati al modello visualizzato</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Cancel</source>
        <translation>Annu&amp;lla</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Model</source>
        <translation>Modello</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Results</source>
        <translation>Risultati</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calibration budget</source>
        <translation>Bilancio di taratura</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>An example model is loaded: edit it, open a model file, or run it.</source>
        <translation>È caricato un modello di esempio: modificalo, apri un file di modello oppure eseguilo.</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>The last run&apos;s model and results as a PDF report</source>
        <translation>Modello e risultati dell’ultima esecuzione in un rapporto PDF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run the model first: the report shows its results</source>
        <translation>Esegui prima il modello: il rapporto ne riporta i risultati</translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>The model has %n problem(s), listed under the outputs: correct them and run again.</source>
        <translation>
            <numerusform>Il modello ha %n problema, elencato sotto le grandezze di uscita: correggilo ed esegui di nuovo.</numerusform>
            <numerusform>Il modello ha %n problemi, elencati sotto le grandezze di uscita: correggili ed esegui di nuovo.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Evaluating: the GUM framework, then %1.</source>
        <translation>Calcolo in corso: metodo GUM, poi %1.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Monte Carlo until its results are stable</source>
        <translation>metodo Monte Carlo fino alla stabilizzazione dei risultati</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%L1 Monte Carlo trials</source>
        <translation>%L1 prove Monte Carlo</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Cancelling…</source>
        <translation>Annullamento…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%L1 trials (adaptive, at most %L2)</source>
        <translation>%L1 prove (adattivo, al massimo %L2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%L1 of %L2 trials</source>
        <translation>%L1 di %L2 prove</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Evaluated in %1 s.</source>
        <translation>Calcolo eseguito in %1 s.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Cancelled after %L1 trials. %2</source>
        <translation>Annullato dopo %L1 prove. %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The results shown are those of the run before.</source>
        <translation>I risultati mostrati sono quelli dell’esecuzione precedente.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The model could not be evaluated: %1</source>
        <translation>Impossibile valutare il modello: %1</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>%1 not saved: the model has %n problem(s), listed under the outputs; correct them first (a model file with them could not be opened again).</source>
        <translation>
            <numerusform>%1 non salvato: il modello ha %n problema, elencato sotto le grandezze di uscita; correggilo prima (un file di modello che lo contenesse non potrebbe essere riaperto).</numerusform>
            <numerusform>%1 non salvato: il modello ha %n problemi, elencati sotto le grandezze di uscita; correggili prima (un file di modello che li contenesse non potrebbe essere riaperto).</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>%1 not saved: %2. Choose another folder or name.</source>
        <translation>%1 non salvato: %2. Scegli un’altra cartella o un altro nome.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Saved the model as %1.</source>
        <translation>Modello salvato come %1.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 cannot be opened: %2.</source>
        <translation>Impossibile aprire %1: %2.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 cannot be opened: it has %L2 bytes, far more than a model file; choose the *.model.json file.</source>
        <translation>Impossibile aprire %1: occupa %L2 byte, molti più di un file di modello; scegli il file *.model.json.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The model was not opened: %1</source>
        <translation>Il modello non è stato aperto: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Opened %1.</source>
        <translation>%1 aperto.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Uncertainty evaluation</source>
        <translation>Valutazione dell’incertezza</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Writing %1…</source>
        <translation>Scrittura di %1…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Exported the report as %1.</source>
        <translation>Rapporto esportato come %1.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The report was not exported: %1</source>
        <translation>Il rapporto non è stato esportato: %1</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Open a model</source>
        <translation>Apri un modello</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uncertainty models (*.model.json);;JSON files (*.json);;All files (*)</source>
        <translation>Modelli di incertezza (*.model.json);;File JSON (*.json);;Tutti i file (*)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Save the model</source>
        <translation>Salva il modello</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uncertainty models (*.model.json)</source>
        <translation>Modelli di incertezza (*.model.json)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Export the report</source>
        <translation>Esporta il rapporto</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>PDF document (*.pdf)</source>
        <translation>Documento PDF (*.pdf)</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::WorkbenchResults</name>
    <message>
        <location filename="../ui/src/workbench_results.cpp" line="+96"/>
        <source>Probability density</source>
        <translation>Densità di probabilità</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Monte Carlo, %L1 trials</source>
        <translation>Monte Carlo, %L1 prove</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>GUM framework: t, ν_eff = %1</source>
        <translation>Metodo GUM: t, ν_eff = %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>GUM framework: normal</source>
        <translation>Metodo GUM: normale</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>GUM interval</source>
        <translation>Intervallo GUM</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Monte Carlo interval</source>
        <translation>Intervallo Monte Carlo</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Monte Carlo shortest interval</source>
        <translation>Intervallo Monte Carlo più breve</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>The model was changed after this run: the results are of the model as it was run. Run again to update them.</source>
        <translation>Il modello è stato modificato dopo questa esecuzione: i risultati si riferiscono al modello com’era quando è stato eseguito. Eseguilo di nuovo per aggiornarli.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&lt;b&gt;GUM framework&lt;/b&gt;</source>
        <translation>&lt;b&gt;Metodo GUM&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Monte Carlo&lt;/b&gt;</source>
        <translation>&lt;b&gt;Metodo Monte Carlo&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Estimate / mean:</source>
        <translation>Stima / media:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard uncertainty u:</source>
        <translation>Incertezza tipo u:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Effective degrees of freedom ν_eff:</source>
        <translation>Gradi di libertà effettivi ν_eff:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coverage factor k:</source>
        <translation>Fattore di copertura k:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Expanded uncertainty U:</source>
        <translation>Incertezza estesa U:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trials:</source>
        <translation>Prove:</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Probabilistically symmetric (JCGM 101 §7.7)</source>
        <translation>Probabilisticamente simmetrico (JCGM 101 §7.7)</translation>
    </message>
    <message>
        <location line="+37"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="+74"/>
        <location line="+13"/>
        <location line="+70"/>
        <source>Input</source>
        <translation>Grandezza d’ingresso</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="+0"/>
        <source>Value</source>
        <translation>Valore</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="+1"/>
        <source>u</source>
        <translation>u</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="+0"/>
        <source>Sensitivity coefficient c</source>
        <translation>Coefficiente di sensibilità c</translation>
    </message>
    <message>
        <location line="+0"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="+1"/>
        <source>Contribution c·u</source>
        <translation>Contributo c·u</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="+0"/>
        <source>Share (%)</source>
        <translation>Quota (%)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&lt;b&gt;Budget&lt;/b&gt; (GUM framework)</source>
        <translation>&lt;b&gt;Bilancio di incertezza&lt;/b&gt; (metodo GUM)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;b&gt;Correlations of the outputs&lt;/b&gt;</source>
        <translation>&lt;b&gt;Correlazioni delle grandezze di uscita&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="-36"/>
        <source>GUM framework</source>
        <translation>Metodo GUM</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../ui/src/workbench_pdf.cpp" line="+0"/>
        <source>Monte Carlo</source>
        <translation>Metodo Monte Carlo</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Run the model to see its results.</source>
        <translation>Esegui il modello per vederne i risultati.</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>&lt;b&gt;Results&lt;/b&gt;</source>
        <translation>&lt;b&gt;Risultati&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;Results: %1&lt;/b&gt;</source>
        <translation>&lt;b&gt;Risultati: %1&lt;/b&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> — %L1 trials, seed %2</source>
        <translation> — %L1 prove, seme %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The adaptive run did not stabilise within %L1 trials: raise the limit or ask for fewer digits.</source>
        <translation>L’esecuzione adattiva non si è stabilizzata entro %L1 prove: aumenta il limite o richiedi meno cifre significative.</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>%1 % coverage interval (symmetric):</source>
        <translation>Intervallo di copertura al %1 % (simmetrico):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shortest %1 % interval:</source>
        <translation>Intervallo più breve al %1 %:</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%L1</source>
        <translation>%L1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>PASS</source>
        <translation>ESITO POSITIVO</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>FAIL</source>
        <translation>ESITO NEGATIVO</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GUM validated by Monte Carlo (JCGM 101 §8)</source>
        <translation>GUM validato dal metodo Monte Carlo (JCGM 101 §8)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GUM not validated by Monte Carlo (JCGM 101 §8)</source>
        <translation>GUM non validato dal metodo Monte Carlo (JCGM 101 §8)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>δ = %1, d_low = %2, d_high = %3 (u to %4 significant digits)</source>
        <translation>δ = %1, d_low = %2, d_high = %3 (u a %4 cifre significative)</translation>
    </message>
    <message>
        <location filename="../ui/src/workbench_pdf.cpp" line="-68"/>
        <source>Model</source>
        <translation>Modello</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Outputs</source>
        <translation>Grandezze di uscita</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Output</source>
        <translation>Grandezza di uscita</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Expression</source>
        <translation>Espressione</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Inputs</source>
        <translation>Grandezze d’ingresso</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Distribution</source>
        <translation>Distribuzione</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Parameters</source>
        <translation>Parametri</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Degrees of freedom</source>
        <translation>Gradi di libertà</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Expectation</source>
        <translation>Valore atteso</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Standard uncertainty</source>
        <translation>Incertezza tipo</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Correlations</source>
        <translation>Correlazioni</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>None: the inputs are independent.</source>
        <translation>Nessuna: le grandezze d’ingresso sono indipendenti.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>r</source>
        <translation>r</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>adaptive (JCGM 101 §7.9) to %1 significant digits, at most %L2 trials</source>
        <translation>adattivo (JCGM 101 §7.9) a %1 cifre significative, al massimo %L2 prove</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%L1 trials</source>
        <translation>%L1 prove</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settings</source>
        <translation>Impostazioni</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Coverage probability: %1. Monte Carlo: %2, seed %3. GUM framework: %4.</source>
        <translation>Probabilità di copertura: %1. Metodo Monte Carlo: %2, seme %3. Metodo GUM: %4.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>with the higher-order terms (JCGM 100 §5.1.2)</source>
        <translation>con i termini di ordine superiore (JCGM 100 §5.1.2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>first order</source>
        <translation>al primo ordine</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Output %1</source>
        <translation>Grandezza di uscita %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Estimate / mean</source>
        <translation>Stima / media</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard uncertainty u</source>
        <translation>Incertezza tipo u</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 % coverage interval</source>
        <translation>Intervallo di copertura al %1 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 (probabilistically symmetric)</source>
        <translation>%1 (probabilisticamente simmetrico)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Shortest %1 % interval</source>
        <translation>Intervallo più breve al %1 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Effective degrees of freedom</source>
        <translation>Gradi di libertà effettivi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Coverage factor k</source>
        <translation>Fattore di copertura k</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Expanded uncertainty U</source>
        <translation>Incertezza estesa U</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trials</source>
        <translation>Prove</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>PASS: GUM validated by Monte Carlo (JCGM 101 §8).</source>
        <translation>ESITO POSITIVO: GUM validato dal metodo Monte Carlo (JCGM 101 §8).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>FAIL: GUM not validated by Monte Carlo (JCGM 101 §8).</source>
        <translation>ESITO NEGATIVO: GUM non validato dal metodo Monte Carlo (JCGM 101 §8).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>δ = %1, d_low = %2, d_high = %3.</source>
        <translation>δ = %1, d_low = %2, d_high = %3.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Budget (GUM framework):</source>
        <translation>Bilancio di incertezza (metodo GUM):</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Uncertainty evaluation</source>
        <translation>Valutazione dell’incertezza</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Uncertainty evaluation: %1</source>
        <translation>Valutazione dell’incertezza: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>TriaxCal uncertainty workbench, %1. The GUM framework (JCGM 100:2008) and Monte Carlo (JCGM 101:2008) on the same model, compared as JCGM 101 §8 says.</source>
        <translation>TriaxCal, calcolo dell’incertezza, %1. Metodo GUM (JCGM 100:2008) e metodo Monte Carlo (JCGM 101:2008) applicati allo stesso modello e confrontati come indicato in JCGM 101 §8.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Results</source>
        <translation>Risultati</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%L1 Monte Carlo trials, seed %2.</source>
        <translation>%L1 prove Monte Carlo, seme %2.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The adaptive run did not stabilise within its limit.</source>
        <translation>L’esecuzione adattiva non si è stabilizzata entro il limite impostato.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Correlations of the outputs</source>
        <translation>Correlazioni delle grandezze di uscita</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>GUM framework:</source>
        <translation>Metodo GUM:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Monte Carlo:</source>
        <translation>Metodo Monte Carlo:</translation>
    </message>
</context>
</TS>
