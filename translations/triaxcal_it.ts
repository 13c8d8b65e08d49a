<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="+27"/>
        <source>Calibration of 3-axis accelerometers on a vibration exciter.</source>
        <translation>Taratura di accelerometri triassiali su eccitatore di vibrazioni.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The database file.</source>
        <translation>Il file del database.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Offer the short sweep (4 frequencies) first.</source>
        <translation>Proponi come prima scelta la scansione in frequenza ridotta (4 frequenze).</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>TriaxCal</source>
        <translation>TriaxCal</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The database %1 cannot be opened:
%2</source>
        <translation>Impossibile aprire il database %1:
%2</translation>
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
        <location filename="../ui/src/calibrate_page.cpp" line="+36"/>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>&lt;h2&gt;New calibration&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Nuova taratura&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Full sweep: six planes, ω = 0° and 45°, 29 frequencies 5 Hz to 3150 Hz</source>
        <translation>Scansione in frequenza completa: sei piani, ω = 0° e 45°, 29 frequenze da 5 Hz a 3150 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Short sweep: six planes, ω = 0° and 45°, 10, 80, 630 and 2500 Hz</source>
        <translation>Scansione in frequenza ridotta: sei piani, ω = 0° e 45°, 10, 80, 630 e 2500 Hz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> °C</source>
        <translation> °C</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> %RH</source>
        <translation> %RH</translation>
    </message>
    <message>
        <location line="+1"/>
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
        <location line="+199"/>
        <source>Preparing…</source>
        <translation>Preparazione…</translation>
    </message>
    <message>
        <location line="-196"/>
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
        <location line="+2"/>
        <source>&amp;New calibration</source>
        <translation>&amp;Nuova taratura</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Measuring…</source>
        <translation>Misura in corso…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Pausing after the point being measured…</source>
        <translation>Messa in pausa al termine del punto in corso di misura…</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 ω=%2° at %3 Hz, attempt %4 rejected: %5</source>
        <translation>%1 ω=%2° a %3 Hz, tentativo %4 scartato: %5</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Evaluating %1 Hz (%2 of %3)…</source>
        <translation>Elaborazione a %1 Hz (%2 di %3)…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>This reference sensor is past its due date: have it recalibrated and enter its new certificate under Reference sensors, or choose another.</source>
        <translation>La taratura di questo sensore di riferimento è scaduta: fallo ritarare e inserisci il nuovo certificato di taratura in Sensori di riferimento, oppure scegline un altro.</translation>
    </message>
    <message>
        <location line="+19"/>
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
        <location line="+5"/>
        <source>%1 %2 (the simulated reference, entered at start)</source>
        <translation>%1 %2 (il riferimento simulato, inserito all’avvio)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Calibrations with real instruments need a plan of your own positions and frequencies, which this version cannot edit yet; use the simulated rig under Settings.</source>
        <translation>Le tarature con strumenti reali richiedono un programma di misura con posizioni e frequenze proprie, che questa versione non consente ancora di modificare; usa il banco simulato in Impostazioni.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Environment: %1 °C, %2 %RH</source>
        <translation>Condizioni ambientali: %1 °C, %2 %RH</translation>
    </message>
    <message>
        <location line="+10"/>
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
        <location line="+12"/>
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
        <source>&lt;b&gt;The calibration is paused.&lt;/b&gt; %1 Everything measured so far is kept; continue when ready.</source>
        <translation>&lt;b&gt;La taratura è in pausa.&lt;/b&gt; %1 Tutte le misure eseguite finora sono conservate; riprendi quando tutto è pronto.</translation>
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
        <location filename="../ui/src/calibration_runner.cpp" line="+192"/>
        <source>The database %1 cannot be opened: %2</source>
        <translation>Impossibile aprire il database %1: %2</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>The calibration was recorded, but its evaluation failed: %1</source>
        <translation>La taratura è stata registrata, ma la sua elaborazione non è riuscita: %1</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::DevicesPage</name>
    <message>
        <location filename="../ui/src/devices_page.cpp" line="+104"/>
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
        <location filename="../ui/src/first_start_page.cpp" line="+41"/>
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
    <name>triaxcal::ui::HomePage</name>
    <message>
        <location filename="../ui/src/home_page.cpp" line="+44"/>
        <source>&amp;New calibration</source>
        <translation>&amp;Nuova taratura</translation>
    </message>
    <message>
        <location line="+5"/>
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
        <location line="+9"/>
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
        <location line="+15"/>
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
        <location line="+10"/>
        <source>Plane %1 has no characterisation: it is characterised before its first calibration.</source>
        <translation>Il piano %1 non ha ancora una caratterizzazione: verrà caratterizzato prima di essere usato per la prima taratura.</translation>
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
        <location filename="../ui/src/main_window.cpp" line="+32"/>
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
        <location line="+0"/>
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
        <location line="+18"/>
        <source>&amp;Session</source>
        <translation>&amp;Sessione</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sign &amp;out</source>
        <translation>&amp;Disconnetti</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Signed in as %1 (%2)</source>
        <translation>Accesso eseguito come %1 (%2)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A calibration is running: pause or abort it before signing out.</source>
        <translation>Una taratura è in corso: mettila in pausa o interrompila prima di disconnetterti.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Pausing the calibration; the window closes when the point being measured is stored.</source>
        <translation>Messa in pausa della taratura in corso; la finestra si chiuderà quando il punto in corso di misura sarà registrato.</translation>
    </message>
</context>
<context>
    <name>triaxcal::ui::MountingView</name>
    <message>
        <location filename="../ui/src/mounting_view.cpp" line="+40"/>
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
    <name>triaxcal::ui::ReferencesPage</name>
    <message>
        <location filename="../ui/src/references_page.cpp" line="+70"/>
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
    <name>triaxcal::ui::ResultsPage</name>
    <message>
        <location filename="../ui/src/results_page.cpp" line="+105"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;No calibration chosen yet.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Nessuna taratura ancora selezionata.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+3"/>
        <source>Frequency (Hz)</source>
        <translation>Frequenza (Hz)</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Main sensitivity (LSB per m/s²)</source>
        <translation>Sensibilità principale (LSB per m/s²)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Maximum transverse sensitivity (%)</source>
        <translation>Sensibilità trasversale massima (%)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Export the main sensitivities…</source>
        <translation>Esporta le sensibilità principali…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the transverse sensitivities…</source>
        <translation>Esporta le sensibilità trasversali…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>Immagine PNG (*.png);;Disegno SVG (*.svg);;Documento PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+8"/>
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
        <location line="+162"/>
        <source>Sxx</source>
        <translation>Sxx</translation>
    </message>
    <message>
        <location line="-161"/>
        <source>U(Sxx)</source>
        <translation>U(Sxx)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+160"/>
        <source>Syy</source>
        <translation>Syy</translation>
    </message>
    <message>
        <location line="-159"/>
        <source>U(Syy)</source>
        <translation>U(Syy)</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+158"/>
        <source>Szz</source>
        <translation>Szz</translation>
    </message>
    <message>
        <location line="-157"/>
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
        <location line="+3"/>
        <location line="+53"/>
        <source>CSV table (*.csv)</source>
        <translation>Tabella CSV (*.csv)</translation>
    </message>
    <message>
        <location line="-49"/>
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
        <location line="+8"/>
        <source>&amp;Budget</source>
        <translation>&amp;Bilancio di incertezza</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;Calibration %1, %2 of %3 frequencies evaluated, model %4.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Taratura %1, %2 frequenze elaborate su %3, modello di correzione %4.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;The results cannot be read: %1&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Impossibile leggere i risultati: %1&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;This calibration has not been evaluated yet.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Questa taratura non è ancora stata elaborata.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h2&gt;Results&lt;/h2&gt;&lt;p&gt;Calibration %1, revision %2.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Risultati&lt;/h2&gt;&lt;p&gt;Taratura %1, revisione %2.&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+38"/>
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
        <location line="+67"/>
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
    <name>triaxcal::ui::SettingsPage</name>
    <message>
        <location filename="../ui/src/settings_page.cpp" line="+32"/>
        <source>&lt;h2&gt;Settings&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Impostazioni&lt;/h2&gt;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>General</source>
        <translation>Generali</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Offer the &amp;short sweep (4 frequencies) first</source>
        <translation>Proponi come prima scelta la scansione in frequenza &amp;ridotta (4 frequenze)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Language:</source>
        <translation>&amp;Lingua:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Bench</source>
        <translation>Banco di misura</translation>
    </message>
    <message>
        <location line="+6"/>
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
        <source>Drivers available</source>
        <translation>Driver disponibili</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Serial ports present (for a MEMS board on TXB/1):</source>
        <translation>Porte seriali presenti (per una scheda MEMS su TXB/1):</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>TriaxCal starts in this language the next time it is opened.</source>
        <translation>TriaxCal userà questa lingua dal prossimo avvio.</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>No serial port found.</source>
        <translation>Nessuna porta seriale trovata.</translation>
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
        <location filename="../ui/src/users_page.cpp" line="+36"/>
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
        <location line="+78"/>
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
</TS>
