<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>control</name>
    <message>
        <source>--model: &apos;%1&apos; is not WM,ZM (e.g. 12,1)</source>
        <translation>--model: &apos;%1&apos; ist nicht WM,ZM (z. B. 12,1)</translation>
    </message>
</context>
<context>
    <name>posicast::app</name>
    <message>
        <source>%1: --lang needs a language code, e.g. --lang de</source>
        <translation>%1: --lang braucht einen Sprachcode, z. B. --lang de</translation>
    </message>
    <message>
        <source>posicast: unknown option &apos;%1&apos; (see posicast --help)</source>
        <translation>posicast: unbekannte Option &apos;%1&apos; (siehe posicast --help)</translation>
    </message>
</context>
<context>
    <name>posicast::cli</name>
    <message>
        <source>Show this help.</source>
        <translation>Diese Hilfe anzeigen.</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>unerwartetes Argument &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a finite number</source>
        <translation>%1: &apos;%2&apos; ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a whole number</source>
        <translation>%1: &apos;%2&apos; ist keine ganze Zahl</translation>
    </message>
    <message>
        <source>Print the result as JSON.</source>
        <translation>Das Ergebnis als JSON ausgeben.</translation>
    </message>
    <message>
        <source>Run &apos;posicast-cli COMMAND --help&apos; for the options of one command.</source>
        <translation>&apos;posicast-cli BEFEHL --help&apos; zeigt die Optionen eines Befehls.</translation>
    </message>
    <message>
        <source>Show what Posicast does, headless (the README&apos;s run command).</source>
        <translation>Zeigt ohne Bildschirm, was Posicast tut (der Startbefehl des README).</translation>
    </message>
    <message>
        <source>posicast-cli: unknown option &apos;%1&apos; (see posicast-cli --help)</source>
        <translation>posicast-cli: unbekannte Option &apos;%1&apos; (siehe posicast-cli --help)</translation>
    </message>
    <message>
        <source>posicast-cli: unknown command &apos;%1&apos; (see posicast-cli --help)</source>
        <translation>posicast-cli: unbekannter Befehl &apos;%1&apos; (siehe posicast-cli --help)</translation>
    </message>
    <message>
        <source>First frequency ratio ω/ωn (default 0.5).</source>
        <translation>Erstes Frequenzverhältnis ω/ωn (Vorgabe 0,5).</translation>
    </message>
    <message>
        <source>Last frequency ratio ω/ωn (default 1.5).</source>
        <translation>Letztes Frequenzverhältnis ω/ωn (Vorgabe 1,5).</translation>
    </message>
    <message>
        <source>Number of ratios (default 21).</source>
        <translation>Anzahl der Verhältnisse (Vorgabe 21).</translation>
    </message>
    <message>
        <source>Residual vibration of a shaper against the frequency ratio ω/ωn (the sensitivity curve).</source>
        <translation>Restschwingung eines Shapers über dem Frequenzverhältnis ω/ωn (die Empfindlichkeitskurve).</translation>
    </message>
    <message>
        <source>Residual vibration V [%] of the %1 shaper (impulses: %2, duration %3 s) against ω/ωn</source>
        <translation>Restschwingung V [%] des %1-Shapers (Impulse: %2, Dauer %3 s) über ω/ωn</translation>
    </message>
    <message>
        <source>  column %1: mode ωn = %2 rad/s, ζ = %3</source>
        <translation>  Spalte %1: Mode ωn = %2 rad/s, ζ = %3</translation>
    </message>
    <message>
        <source>V%1 [%]</source>
        <translation>V%1 [%]</translation>
    </message>
    <message>
        <source>Residual vibration of a shaper against the frequency ratio (sensitivity curve).</source>
        <translation>Restschwingung eines Shapers über dem Frequenzverhältnis (Empfindlichkeitskurve).</translation>
    </message>
    <message>
        <source>Also show the taps at this sample rate [Hz].</source>
        <translation>Zusätzlich die Abgriffe bei dieser Abtastrate [Hz] zeigen.</translation>
    </message>
    <message>
        <source>Design an impulse shaper and print its impulses (times in s).</source>
        <translation>Einen Impuls-Shaper entwerfen und seine Impulse ausgeben (Zeiten in s).</translation>
    </message>
    <message>
        <source>%1 shaper: impulses: %2, duration %3 s</source>
        <translation>%1-Shaper: Impulse: %2, Dauer %3 s</translation>
    </message>
    <message>
        <source>  tolerable vibration V = %1 %</source>
        <translation>  tolerierbare Schwingung V = %1 %</translation>
    </message>
    <message>
        <source>  mode %1: ωn = %2 rad/s (%3 Hz), ζ = %4, residual vibration %5 %</source>
        <translation>  Mode %1: ωn = %2 rad/s (%3 Hz), ζ = %4, Restschwingung %5 %</translation>
    </message>
    <message>
        <source>time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>amplitude</source>
        <translation>Amplitude</translation>
    </message>
    <message>
        <source>sum of amplitudes: %1</source>
        <translation>Summe der Amplituden: %1</translation>
    </message>
    <message>
        <source>Sampled at %1 Hz: taps: %2, up to %3 samples (impulses between samples split linearly over both neighbours)</source>
        <translation>Abgetastet mit %1 Hz: Abgriffe: %2, bis %3 Abtastwerte (Impulse zwischen Abtastwerten linear auf beide Nachbarn verteilt)</translation>
    </message>
    <message>
        <source>delay [samples]</source>
        <translation>Verzögerung [Abtastwerte]</translation>
    </message>
    <message>
        <source>gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Estimate of A = wm^2/wn^2 (seed 000 Eq. 13).</source>
        <translation>Schätzwert von A = wm^2/wn^2 (Vorlage 000, Gl. 13).</translation>
    </message>
    <message>
        <source>Estimate of B = 2 (zeta wn - zeta_m wm)/wn^2 [s].</source>
        <translation>Schätzwert von B = 2 (zeta wn - zeta_m wm)/wn^2 [s].</translation>
    </message>
    <message>
        <source>Reference model M: wm [rad/s] and zeta_m (default 12,1: 144/(s+12)^2).</source>
        <translation>Referenzmodell M: wm [rad/s] und zeta_m (Vorgabe 12,1: 144/(s+12)^2).</translation>
    </message>
    <message>
        <source>Guard A_min &gt; 0 (default 0.01).</source>
        <translation>Schranke A_min &gt; 0 (Vorgabe 0,01).</translation>
    </message>
    <message>
        <source>Guard zeta_max in (0, 1) (default 0.9).</source>
        <translation>Schranke zeta_max in (0, 1) (Vorgabe 0,9).</translation>
    </message>
    <message>
        <source>From an estimate (A, B) to the mode (wn, zeta) and the delayed-input shaper (T, K1, K2), seed 000 Eq. 17-18.</source>
        <translation>Vom Schätzwert (A, B) zur Eigenform (wn, zeta) und zum Shaper mit verzögertem Eingang (T, K1, K2), Vorlage 000, Gl. 17-18.</translation>
    </message>
    <message>
        <source>--A and --B are required</source>
        <translation>--A und --B sind erforderlich</translation>
    </message>
    <message>
        <source>Reference model: ωm = %1 rad/s, ζm = %2</source>
        <translation>Referenzmodell: ωm = %1 rad/s, ζm = %2</translation>
    </message>
    <message>
        <source>Estimate: A = %1, B = %2 s</source>
        <translation>Schätzwert: A = %1, B = %2 s</translation>
    </message>
    <message>
        <source>Mode (Eq. 17): ωn = %1 rad/s (%2 Hz), ζ = %3</source>
        <translation>Eigenform (Gl. 17): ωn = %1 rad/s (%2 Hz), ζ = %3</translation>
    </message>
    <message>
        <source>Delayed-input shaper (Eq. 18): T = %1 s, K1 = %2, K2 = %3</source>
        <translation>Shaper mit verzögertem Eingang (Gl. 18): T = %1 s, K1 = %2, K2 = %3</translation>
    </message>
    <message>
        <source>Guard A_min acted: A = %1 &lt; %2, computed with A = %2</source>
        <translation>Schranke A_min hat gegriffen: A = %1 &lt; %2, gerechnet mit A = %2</translation>
    </message>
    <message>
        <source>Guard ζ_max acted: Eq. 17 gives ζ = %1, |ζ| ≥ %2, computed with ζ = %3</source>
        <translation>Schranke ζ_max hat gegriffen: Gl. 17 ergibt ζ = %1, |ζ| ≥ %2, gerechnet mit ζ = %3</translation>
    </message>
    <message>
        <source>No guard acted.</source>
        <translation>Keine Schranke hat gegriffen.</translation>
    </message>
    <message>
        <source>Map an estimate (A, B) to wn, zeta, T, K1, K2 (seed 000 Eq. 17-18).</source>
        <translation>Einen Schätzwert (A, B) auf wn, zeta, T, K1, K2 abbilden (Vorlage 000, Gl. 17-18).</translation>
    </message>
    <message>
        <source>  residual vibration of the sampled taps on mode %1: %2 %</source>
        <translation>  Restschwingung der abgetasteten Abgriffe auf Mode %1: %2 %</translation>
    </message>
    <message>
        <source>(none given)</source>
        <translation>(keine angegeben)</translation>
    </message>
    <message>
        <source>arm, pendulum or a rig file.</source>
        <translation>arm, pendulum oder eine Prüfstandsdatei.</translation>
    </message>
    <message>
        <source>RIG</source>
        <translation>PRÜFSTAND</translation>
    </message>
    <message>
        <source>METHOD</source>
        <translation>METHODE</translation>
    </message>
    <message>
        <source>Design from the &apos;model&apos; (default) or the &apos;paper&apos; modes.</source>
        <translation>Aus den Moden des Modells (&apos;model&apos;, Standard) oder der Veröffentlichung (&apos;paper&apos;) entwerfen.</translation>
    </message>
    <message>
        <source>SOURCE</source>
        <translation>QUELLE</translation>
    </message>
    <message>
        <source>The closed-loop modes of a rig, computed from its model and as the seed gives them.</source>
        <translation>Die Moden des geschlossenen Regelkreises eines Prüfstands, aus seinem Modell berechnet und wie die Vorlage sie angibt.</translation>
    </message>
    <message>
        <source>--modes: &apos;%1&apos; is not model or paper</source>
        <translation>--modes: &apos;%1&apos; ist weder model noch paper</translation>
    </message>
    <message>
        <source>--modes: this rig has no %1 modes</source>
        <translation>--modes: dieser Prüfstand hat keine %1-Moden</translation>
    </message>
    <message>
        <source>Rig %1: closed-loop modes (linearised at rest, loop closed)</source>
        <translation>Prüfstand %1: Moden des geschlossenen Kreises (in der Ruhelage linearisiert, Kreis geschlossen)</translation>
    </message>
    <message>
        <source>Computed from the model:</source>
        <translation>Aus dem Modell berechnet:</translation>
    </message>
    <message>
        <source>As the seed reports them:</source>
        <translation>Wie die Vorlage sie angibt:</translation>
    </message>
    <message>
        <source>%1 shaper from the %2 modes: %3 impulses over %4 s</source>
        <translation>%1-Shaper aus den %2-Moden: %3 Impulse über %4 s</translation>
    </message>
    <message>
        <source>  residual vibration on the computed mode %1 rad/s: %2 %</source>
        <translation>  Restschwingung auf der berechneten Mode %1 rad/s: %2 %</translation>
    </message>
    <message>
        <source>Closed-loop modes of a rig, computed and as the seed gives them.</source>
        <translation>Moden des geschlossenen Kreises eines Prüfstands, berechnet und laut Vorlage.</translation>
    </message>
    <message>
        <source>arm, pendulum or a rig file (default: the experiment&apos;s rig).</source>
        <translation>arm, pendulum oder eine Prüfstandsdatei (Standard: der Prüfstand des Experiments).</translation>
    </message>
    <message>
        <source>An experiment file or builtin:NAME (default: the rig&apos;s demonstration).</source>
        <translation>Eine Experimentdatei oder builtin:NAME (Standard: die Vorführung des Prüfstands).</translation>
    </message>
    <message>
        <source>FILE</source>
        <translation>DATEI</translation>
    </message>
    <message>
        <source>Run this long instead [s].</source>
        <translation>Stattdessen so lange laufen [s].</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>Design the shaper for this mode (repeatable).</source>
        <translation>Den Shaper für diese Mode entwerfen (wiederholbar).</translation>
    </message>
    <message>
        <source>WN,ZETA</source>
        <translation>WN,ZETA</translation>
    </message>
    <message>
        <source>Design from the rig&apos;s &apos;model&apos; modes or the &apos;paper&apos; ones.</source>
        <translation>Aus den Modellmoden des Prüfstands (&apos;model&apos;) oder denen der Veröffentlichung (&apos;paper&apos;) entwerfen.</translation>
    </message>
    <message>
        <source>Tune the shaper online (RLS).</source>
        <translation>Den Shaper im Betrieb nachstellen (RLS).</translation>
    </message>
    <message>
        <source>Do not tune the shaper online.</source>
        <translation>Den Shaper nicht im Betrieb nachstellen.</translation>
    </message>
    <message>
        <source>Random seed of the rig&apos;s noise.</source>
        <translation>Startwert des Zufallsrauschens des Prüfstands.</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Pace the run in real time (reports jitter).</source>
        <translation>Den Lauf in Echtzeit takten (meldet den Jitter).</translation>
    </message>
    <message>
        <source>Run an experiment on a simulated rig, headless.</source>
        <translation>Ein Experiment auf einem simulierten Prüfstand ohne Oberfläche ausführen.</translation>
    </message>
    <message>
        <source>--adaptive and --no-adaptive exclude each other</source>
        <translation>--adaptive und --no-adaptive schließen einander aus</translation>
    </message>
    <message>
        <source>Rig %1, experiment %2, shaper %3%4, %5 s at %6 Hz, seed %7</source>
        <translation>Prüfstand %1, Experiment %2, Shaper %3%4, %5 s bei %6 Hz, Startwert %7</translation>
    </message>
    <message>
        <source> (adaptive)</source>
        <translation> (adaptiv)</translation>
    </message>
    <message>
        <source>RMS acceleration over the run: %1 g</source>
        <translation>RMS-Beschleunigung über den Lauf: %1 g</translation>
    </message>
    <message>
        <source>Final estimates: A %1, B %2 s, wn %3 rad/s, zeta %4, T %5 s, K1 %6; T within 2 % of its final value from %7 s</source>
        <translation>Endschätzwerte: A %1, B %2 s, wn %3 rad/s, zeta %4, T %5 s, K1 %6; T innerhalb 2 % seines Endwerts ab %7 s</translation>
    </message>
    <message>
        <source>Run an experiment on a simulated rig, headless, and print its metrics.</source>
        <translation>Ein Experiment auf einem simulierten Prüfstand ohne Oberfläche ausführen und seine Kennwerte ausgeben.</translation>
    </message>
    <message>
        <source>--mode: &apos;%1&apos; is not WN,ZETA (rad/s, damping)</source>
        <translation>--mode: &apos;%1&apos; ist nicht WN,ZETA (rad/s, Dämpfung)</translation>
    </message>
    <message>
        <source>none (no LTI controller meets this here)</source>
        <translation>keiner (kein LTI-Regler erfüllt das hier)</translation>
    </message>
    <message>
        <source>all specs</source>
        <translation>alle Spezifikationen</translation>
    </message>
    <message>
        <source>--design FILE|builtin:pendulum is required</source>
        <translation>--design DATEI|builtin:pendulum wird benötigt</translation>
    </message>
    <message>
        <source>Print the result as JSON (every phase; null is an infinite end).</source>
        <translation>Ergebnis als JSON ausgeben (jede Phase; null ist ein unendliches Ende).</translation>
    </message>
    <message>
        <source>The design: a JSON file or builtin:pendulum.</source>
        <translation>Der Entwurf: eine JSON-Datei oder builtin:pendulum.</translation>
    </message>
    <message>
        <source>Print every DEG degrees of phase (text output; default 10).</source>
        <translation>Alle GRAD Grad Phase ausgeben (Textausgabe; Standard 10).</translation>
    </message>
    <message>
        <source>DEG</source>
        <translation>GRAD</translation>
    </message>
    <message>
        <source>QFT bounds of a design: the allowed |L0| [dB] per design frequency and phase.</source>
        <translation>QFT-Schranken eines Entwurfs: das zulässige |L0| [dB] je Entwurfsfrequenz und Phase.</translation>
    </message>
    <message>
        <source>QFT bounds of &apos;%1&apos;: allowed |L0| [dB] per phase [deg]</source>
        <translation>QFT-Schranken von &apos;%1&apos;: zulässiges |L0| [dB] je Phase [Grad]</translation>
    </message>
    <message>
        <source>omega = %1 rad/s</source>
        <translation>omega = %1 rad/s</translation>
    </message>
    <message>
        <source>%1: %2 bound</source>
        <translation>%1: Schranke %2</translation>
    </message>
    <message>
        <source>intersection: %1 bound</source>
        <translation>Schnittmenge: Schranke %1</translation>
    </message>
    <message>
        <source>Points per decade of the re-check between design frequencies (default 50).</source>
        <translation>Punkte je Dekade der Nachprüfung zwischen den Entwurfsfrequenzen (Standard 50).</translation>
    </message>
    <message>
        <source>Check a QFT design over its plant family: per design frequency and spec the worst case against its limit, a dense re-check, and closed-loop stability. Exit status 1 when anything fails.</source>
        <translation>Einen QFT-Entwurf über seine Streckenfamilie prüfen: je Entwurfsfrequenz und Spezifikation den ungünstigsten Fall gegen seine Grenze, eine dichte Nachprüfung und die Stabilität des geschlossenen Kreises. Exit-Status 1, wenn etwas nicht erfüllt ist.</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>erfüllt</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>VERLETZT</translation>
    </message>
    <message>
        <source>QFT check of &apos;%1&apos; over %2 plants</source>
        <translation>QFT-Prüfung von &apos;%1&apos; über %2 Strecken</translation>
    </message>
    <message>
        <source>omega [rad/s]  quantity           worst [dB]  limit [dB]  margin [dB]  L0 vs bound [dB]</source>
        <translation>omega [rad/s]  Größe              schlechtest [dB] Grenze [dB] Reserve [dB] L0 zur Schranke [dB]</translation>
    </message>
    <message>
        <source>Dense re-check (%1 points per decade), the worst point of each:</source>
        <translation>Dichte Nachprüfung (%1 Punkte je Dekade), jeweils der ungünstigste Punkt:</translation>
    </message>
    <message>
        <source>%1: margin %2 dB at %3 rad/s  %4</source>
        <translation>%1: Reserve %2 dB bei %3 rad/s  %4</translation>
    </message>
    <message>
        <source>Closed-loop stability by roots: %1 of %2 plants stable, largest real part %3 1/s</source>
        <translation>Stabilität des geschlossenen Kreises nach Wurzeln: %1 von %2 Strecken stabil, größter Realteil %3 1/s</translation>
    </message>
    <message>
        <source>All checks pass.</source>
        <translation>Alle Prüfungen erfüllt.</translation>
    </message>
    <message>
        <source>Some checks FAIL (see above).</source>
        <translation>Einige Prüfungen VERLETZT (siehe oben).</translation>
    </message>
    <message>
        <source>Record the run as a session (see &apos;posicast-cli sessions&apos;).</source>
        <translation>Den Lauf als Sitzung aufzeichnen (siehe &apos;posicast-cli sessions&apos;).</translation>
    </message>
    <message>
        <source>Session library for --record (default: the setting, else the application-data folder).</source>
        <translation>Sitzungsbibliothek für --record (Standard: die Einstellung, sonst der Anwendungsdatenordner).</translation>
    </message>
    <message>
        <source>Recorded session %1 (%2 frames)</source>
        <translation>Sitzung %1 aufgezeichnet (%2 Frames)</translation>
    </message>
    <message>
        <source>stopped on error</source>
        <translation>wegen Fehler angehalten</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>vollständig</translation>
    </message>
    <message>
        <source>a session id is needed (see &apos;posicast-cli sessions list&apos;)</source>
        <translation>eine Sitzungsnummer fehlt (siehe &apos;posicast-cli sessions list&apos;)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a session id</source>
        <translation>&apos;%1&apos; ist keine Sitzungsnummer</translation>
    </message>
    <message>
        <source>Session library (default: the setting, else the application-data folder).</source>
        <translation>Sitzungsbibliothek (Standard: die Einstellung, sonst der Anwendungsdatenordner).</translation>
    </message>
    <message>
        <source>list: only sessions whose name, rig, notes or a tag contain TEXT.</source>
        <translation>list: nur Sitzungen, deren Name, Prüfstand, Notizen oder ein Schlagwort TEXT enthalten.</translation>
    </message>
    <message>
        <source>TEXT</source>
        <translation>TEXT</translation>
    </message>
    <message>
        <source>export: csv or mat (MATLAB level 5).</source>
        <translation>export: csv oder mat (MATLAB Level 5).</translation>
    </message>
    <message>
        <source>FORMAT</source>
        <translation>FORMAT</translation>
    </message>
    <message>
        <source>export: the file to write.</source>
        <translation>export: die zu schreibende Datei.</translation>
    </message>
    <message>
        <source>No sessions in %1</source>
        <translation>Keine Sitzungen in %1</translation>
    </message>
    <message>
        <source>Session %1: %2</source>
        <translation>Sitzung %1: %2</translation>
    </message>
    <message>
        <source>  started %1, %2</source>
        <translation>  begonnen %1, %2</translation>
    </message>
    <message>
        <source>  rig %1 %2, %3 Hz, %4 frames, %5 s</source>
        <translation>  Prüfstand %1 %2, %3 Hz, %4 Frames, %5 s</translation>
    </message>
    <message>
        <source>  signals:</source>
        <translation>  Signale:</translation>
    </message>
    <message>
        <source>  %1 events</source>
        <translation>  %1 Ereignisse</translation>
    </message>
    <message>
        <source>export needs --out FILE</source>
        <translation>export braucht --out DATEI</translation>
    </message>
    <message>
        <source>--format: &apos;%1&apos; is neither csv nor mat</source>
        <translation>--format: &apos;%1&apos; ist weder csv noch mat</translation>
    </message>
    <message>
        <source>Wrote session %1 (%2 frames) to %3</source>
        <translation>Sitzung %1 (%2 Frames) nach %3 geschrieben</translation>
    </message>
    <message>
        <source>Deleted session %1</source>
        <translation>Sitzung %1 gelöscht</translation>
    </message>
    <message>
        <source>Write every frame to FILE as CSV.</source>
        <translation>Jeden Frame als CSV in DATEI schreiben.</translation>
    </message>
    <message>
        <source>--rig serial:PATH needs the path of the serial port</source>
        <translation>--rig serial:PFAD braucht den Pfad der seriellen Schnittstelle</translation>
    </message>
    <message>
        <source>--model, --baud and --timeout are for --rig serial:PATH</source>
        <translation>--model, --baud und --timeout gelten nur für --rig serial:PFAD</translation>
    </message>
    <message>
        <source>Serial line: %1 telemetry frames, %2 missing, %3 out of order, %4 late; %5 bad frames, %6 malformed; %7 commands sent; the rig dropped %8; %9 reconnects</source>
        <translation>Serielle Leitung: %1 Telemetrie-Frames, %2 fehlend, %3 außer der Reihe, %4 verspätet; %5 fehlerhafte Frames, %6 ungültige; %7 Stellbefehle gesendet; der Prüfstand verwarf %8; %9 Wiederverbindungen</translation>
    </message>
    <message>
        <source>Usage: posicast-cli %1 [options]</source>
        <translation>Aufruf: posicast-cli %1 [Optionen]</translation>
    </message>
    <message>
        <source>Run the simulated flexible arm and two-staged pendulum, each without and with its shaper, and print what happened.</source>
        <translation>Simulierten flexiblen Arm und zweistufiges Pendel je ohne und mit Eingangsformer laufen lassen und ausgeben, was geschah.</translation>
    </message>
    <message>
        <source>Flexible arm (seed 000), operator steps, no shaper</source>
        <translation>Flexibler Arm (Quelle 000), Sprünge des Bedieners, ohne Eingangsformer</translation>
    </message>
    <message>
        <source>Flexible arm, delayed-input shaper tuned online by RLS from A = 1, B = 0 (seed 000 Eq. 17-18)</source>
        <translation>Flexibler Arm, Verzögerungsformer, im Betrieb per RLS eingestellt ab A = 1, B = 0 (Quelle 000 Gl. 17-18)</translation>
    </message>
    <message>
        <source>Two-staged pendulum (seed 001) under the seed&apos;s G and F, square wave, no shaper</source>
        <translation>Zweistufiges Pendel (Quelle 001) mit G und F der Quelle, Rechteckfolge, ohne Eingangsformer</translation>
    </message>
    <message>
        <source>Two-staged pendulum, 27-impulse ZVD shaper from its three closed-loop modes</source>
        <translation>Zweistufiges Pendel, ZVD-Former mit 27 Impulsen aus seinen drei Moden des geschlossenen Kreises</translation>
    </message>
    <message>
        <source>Posicast %1 headless demo: four runs of the simulated rigs, as fast as the machine goes.</source>
        <translation>Posicast %1 – Vorführung ohne Bildschirm: vier Läufe der simulierten Prüfstände, so schnell die Maschine kann.</translation>
    </message>
    <message>
        <source>Compare the overshoot, settling time and RMS acceleration of each pair above.
More: posicast-cli --help; with a display, bash scripts/run.sh opens the workbench.</source>
        <translation>Vergleichen Sie Überschwingen, Einschwingzeit und Effektivwert der Beschleunigung jedes Paares oben.
Mehr: posicast-cli --help; mit Bildschirm öffnet bash scripts/run.sh die Werkbank.</translation>
    </message>
    <message>
        <source>Session %1 (%2) re-run with shaper %3%4: %5 set points, %6 frames</source>
        <translation>Sitzung %1 (%2) neu gerechnet mit Shaper %3%4: %5 Sollwerte, %6 Frames</translation>
    </message>
    <message>
        <source>    time  from -&gt;    to    overshoot [%]     settling [s]     residual acc          RMS acc  ratio</source>
        <translation>    Zeit   von -&gt; nach  Überschwingen [%] Einschwingen [s]    Rest-Beschl.    Effektiv-Beschl. Verh.</translation>
    </message>
    <message>
        <source>RMS acceleration over the run: %1 -&gt; %2 (ratio %3)</source>
        <translation>Effektivwert der Beschleunigung über den Lauf: %1 -&gt; %2 (Verhältnis %3)</translation>
    </message>
    <message>
        <source>whatif: tune the shaper online (RLS).</source>
        <translation>whatif: den Shaper online nachstellen (RLS).</translation>
    </message>
    <message>
        <source>whatif: do not tune the shaper online.</source>
        <translation>whatif: den Shaper nicht online nachstellen.</translation>
    </message>
    <message>
        <source>whatif: design from the rig&apos;s &apos;model&apos; modes or the &apos;paper&apos; ones.</source>
        <translation>whatif: aus den Moden des Modells (&apos;model&apos;) oder der Veröffentlichung (&apos;paper&apos;) auslegen.</translation>
    </message>
    <message>
        <source>whatif: simulate this rig (arm, pendulum or a rig file); needed for sessions of a serial rig.</source>
        <translation>whatif: diesen Prüfstand simulieren (arm, pendulum oder eine Prüfstandsdatei); nötig für Sitzungen eines seriellen Prüfstands.</translation>
    </message>
    <message>
        <source>whatif: record the re-run as a session tagged &apos;what-if&apos;.</source>
        <translation>whatif: den neuen Lauf als Sitzung mit dem Schlagwort &apos;what-if&apos; aufzeichnen.</translation>
    </message>
    <message>
        <source>say which lab server: --server URL (e.g. postgresql://bench1@labserver/posicast), or store one with &apos;posicast-cli lab config --host HOST&apos;</source>
        <translation>welcher Laborserver? --server URL (z. B. postgresql://bench1@labserver/posicast), oder einen mit &apos;posicast-cli lab config --host HOST&apos; speichern</translation>
    </message>
    <message>
        <source>%1. Nothing was changed; run the command again when the server is reachable.</source>
        <translation>%1. Nichts wurde geändert; den Befehl wiederholen, sobald der Server erreichbar ist.</translation>
    </message>
    <message>
        <source>publish needs a session id or --all (not both)</source>
        <translation>publish braucht eine Sitzungsnummer oder --all (nicht beides)</translation>
    </message>
    <message>
        <source>session %1: %2 of %3 frames</source>
        <translation>Sitzung %1: %2 von %3 Frames</translation>
    </message>
    <message>
        <source>%1. The sessions published before stay published; the rest is published by the same command later.</source>
        <translation>%1. Die zuvor veröffentlichten Sitzungen bleiben veröffentlicht; den Rest veröffentlicht derselbe Befehl später.</translation>
    </message>
    <message>
        <source>Every session is already published to %1</source>
        <translation>Jede Sitzung ist bereits auf %1 veröffentlicht</translation>
    </message>
    <message>
        <source>Session %1 was already on %3 as %2</source>
        <translation>Sitzung %1 war bereits auf %3 als %2</translation>
    </message>
    <message>
        <source>Published session %1 as %2 on %3 (%4 frames)</source>
        <translation>Sitzung %1 als %2 auf %3 veröffentlicht (%4 Frames)</translation>
    </message>
    <message>
        <source>No sessions on %1</source>
        <translation>Keine Sitzungen auf %1</translation>
    </message>
    <message>
        <source>  bench %1, user %2%3</source>
        <translation>  Messplatz %1, Benutzer %2%3</translation>
    </message>
    <message>
        <source> (this bench)</source>
        <translation> (dieser Messplatz)</translation>
    </message>
    <message>
        <source>  started %1, published %2</source>
        <translation>  begonnen %1, veröffentlicht %2</translation>
    </message>
    <message>
        <source>  rig %1, shaper %2, %3 Hz, %4 frames, %5 s</source>
        <translation>  Prüfstand %1, Shaper %2, %3 Hz, %4 Frames, %5 s</translation>
    </message>
    <message>
        <source>  tags: %1</source>
        <translation>  Schlagwörter: %1</translation>
    </message>
    <message>
        <source>--db and --server exclude each other: the session is read from the server</source>
        <translation>--db und --server schließen einander aus: die Sitzung wird vom Server gelesen</translation>
    </message>
    <message>
        <source>--record with --server: record what-if runs into the local library (drop --server after fetching) or leave out --record</source>
        <translation>--record mit --server: Was-wäre-wenn-Läufe in die lokale Bibliothek aufzeichnen (nach dem Abholen ohne --server) oder --record weglassen</translation>
    </message>
    <message>
        <source>a session id is needed (see &apos;posicast-cli sessions list --server URL&apos;)</source>
        <translation>eine Sitzungsnummer wird gebraucht (siehe &apos;posicast-cli sessions list --server URL&apos;)</translation>
    </message>
    <message>
        <source>The lab server: a PostgreSQL URL or connection string.</source>
        <translation>Der Laborserver: eine PostgreSQL-URL oder Verbindungszeichenkette.</translation>
    </message>
    <message>
        <source>URL</source>
        <translation>URL</translation>
    </message>
    <message>
        <source>config: the server&apos;s host name or socket folder.</source>
        <translation>config: Rechnername des Servers oder Socket-Ordner.</translation>
    </message>
    <message>
        <source>HOST</source>
        <translation>RECHNER</translation>
    </message>
    <message>
        <source>config: the server&apos;s port.</source>
        <translation>config: Port des Servers.</translation>
    </message>
    <message>
        <source>PORT</source>
        <translation>PORT</translation>
    </message>
    <message>
        <source>config: the database.</source>
        <translation>config: die Datenbank.</translation>
    </message>
    <message>
        <source>NAME</source>
        <translation>NAME</translation>
    </message>
    <message>
        <source>config: this bench&apos;s database role.</source>
        <translation>config: die Datenbankrolle dieses Messplatzes.</translation>
    </message>
    <message>
        <source>ROLE</source>
        <translation>ROLLE</translation>
    </message>
    <message>
        <source>--port: %1 is not in 1..65535</source>
        <translation>--port: %1 liegt nicht in 1..65535</translation>
    </message>
    <message>
        <source>No lab server is set</source>
        <translation>Kein Laborserver eingestellt</translation>
    </message>
    <message>
        <source>The lab library on %1 is up to date (schema %2)</source>
        <translation>Die Laborbibliothek auf %1 ist aktuell (Schema %2)</translation>
    </message>
    <message>
        <source>The lab library on %1 is at schema %2 (was %3). Add a role per bench: see docs/lab-library.md</source>
        <translation>Die Laborbibliothek auf %1 hat Schema %2 (vorher %3). Eine Rolle je Messplatz anlegen: siehe docs/lab-library.md</translation>
    </message>
    <message>
        <source>TLS</source>
        <translation>TLS</translation>
    </message>
    <message>
        <source>not encrypted</source>
        <translation>unverschlüsselt</translation>
    </message>
    <message>
        <source>  %1: %2 sessions</source>
        <translation>  %1: %2 Sitzungen</translation>
    </message>
    <message>
        <source>Create or migrate the lab library on a PostgreSQL server; its status and connection.</source>
        <translation>Die Laborbibliothek auf einem PostgreSQL-Server anlegen oder migrieren; ihr Zustand und die Verbindung.</translation>
    </message>
    <message>
        <source>sessions on the lab server are not deleted from Posicast; delete the local one without --server</source>
        <translation>Sitzungen auf dem Laborserver werden nicht aus Posicast gelöscht; die lokale ohne --server löschen</translation>
    </message>
    <message>
        <source>publish: the local library (default: the setting, else the application-data folder).</source>
        <translation>publish: die lokale Bibliothek (Standard: die Einstellung, sonst der Anwendungsdatenordner).</translation>
    </message>
    <message>
        <source>publish: every session not yet on the server.</source>
        <translation>publish: jede Sitzung, die noch nicht auf dem Server ist.</translation>
    </message>
    <message>
        <source>publish: who recorded (default: the login name); list: only this user&apos;s.</source>
        <translation>publish: wer aufgezeichnet hat (Standard: der Anmeldename); list: nur die dieses Benutzers.</translation>
    </message>
    <message>
        <source>list: name, notes or a tag contain TEXT.</source>
        <translation>list: Name, Notizen oder ein Schlagwort enthalten TEXT.</translation>
    </message>
    <message>
        <source>list: only this rig&apos;s sessions.</source>
        <translation>list: nur die Sitzungen dieses Prüfstands.</translation>
    </message>
    <message>
        <source>list: only this bench&apos;s sessions.</source>
        <translation>list: nur die Sitzungen dieses Messplatzes.</translation>
    </message>
    <message>
        <source>BENCH</source>
        <translation>MESSPLATZ</translation>
    </message>
    <message>
        <source>list: only sessions with this tag.</source>
        <translation>list: nur Sitzungen mit diesem Schlagwort.</translation>
    </message>
    <message>
        <source>TAG</source>
        <translation>SCHLAGWORT</translation>
    </message>
    <message>
        <source>list: only sessions recorded with this shaper.</source>
        <translation>list: nur mit diesem Shaper aufgezeichnete Sitzungen.</translation>
    </message>
    <message>
        <source>list: started at or after (ISO 8601 date or time, UTC).</source>
        <translation>list: begonnen am oder nach (ISO-8601-Datum oder -Zeit, UTC).</translation>
    </message>
    <message>
        <source>DATE</source>
        <translation>DATUM</translation>
    </message>
    <message>
        <source>list: started before (ISO 8601 date or time, UTC).</source>
        <translation>list: begonnen vor (ISO-8601-Datum oder -Zeit, UTC).</translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (publish, list, show, export or whatif with --server)</source>
        <translation>unbekannte Aktion &apos;%1&apos; (publish, list, show, export oder whatif mit --server)</translation>
    </message>
    <message>
        <source>   time    from -&gt;     to   overshoot  settling(%1 %)  residual RMS  RMS acc [g]</source>
        <translation>   Zeit     von -&gt;    nach Überschwingen Ausregel(%1 %)  Rest-RMS      RMS Beschl. [g]</translation>
    </message>
    <message>
        <source>Each column: original, what if. Settling in a %1 % band, residual = half the peak-to-peak acceleration after the move.</source>
        <translation>Je Spalte: Original, Was-wäre-wenn. Einschwingen in ein %1-%-Band, Rest = halbe Spitze-Spitze-Beschleunigung nach der Bewegung.</translation>
    </message>
    <message>
        <source>  metrics of %1 per step (settling in a %2 % band, residual RMS from %3 s):</source>
        <translation>  Kennwerte von %1 je Sprung (Einschwingen in ein %2-%-Band, Rest-Effektivwert ab %3 s):</translation>
    </message>
    <message>
        <source>    %1 s  %2 -&gt; %3: overshoot %4 %, settling %5 s, residual RMS %6</source>
        <translation>    %1 s  %2 -&gt; %3: Überschwingen %4 %, Einschwingzeit %5 s, Rest-Effektivwert %6</translation>
    </message>
    <message>
        <source>not settled</source>
        <translation>nicht eingeschwungen</translation>
    </message>
    <message>
        <source>Loop rate [Hz] (default 1000).</source>
        <translation>Schleifenrate [Hz] (Vorgabe 1000).</translation>
    </message>
    <message>
        <source>HZ</source>
        <translation>HZ</translation>
    </message>
    <message>
        <source>Measure this long [s] (default 10).</source>
        <translation>So lange messen [s] (Vorgabe 10).</translation>
    </message>
    <message>
        <source>Measure the real-time worker&apos;s wake-up lateness on this machine (as cyclictest does).</source>
        <translation>Die Aufwachverspätung des Echtzeit-Workers auf diesem Rechner messen (wie cyclictest).</translation>
    </message>
    <message>
        <source>--rate: %1 Hz is outside 1 to 100000 Hz</source>
        <translation>--rate: %1 Hz liegt außerhalb von 1 bis 100000 Hz</translation>
    </message>
    <message>
        <source>--duration: %1 s is outside (0, 86400] s</source>
        <translation>--duration: %1 s liegt außerhalb von (0, 86400] s</translation>
    </message>
    <message>
        <source>Pacing loop at %1 Hz for %2 s: %3%4</source>
        <translation>Taktschleife mit %1 Hz für %2 s: %3%4</translation>
    </message>
    <message>
        <source>Wake-up lateness over %1 wake-ups: p50 %2 us, p99 %3 us, p99.9 %4 us, max %5 us</source>
        <translation>Aufwachverspätung über %1 Aufwachvorgänge: p50 %2 us, p99 %3 us, p99,9 %4 us, max %5 us</translation>
    </message>
    <message>
        <source>Missed deadlines (woke more than one period late) %1, ticks skipped %2</source>
        <translation>Verpasste Termine (mehr als eine Periode zu spät aufgewacht) %1, übersprungene Takte %2</translation>
    </message>
    <message>
        <source>Measure the real-time loop&apos;s wake-up lateness on this machine (as cyclictest).</source>
        <translation>Die Aufwachverspätung der Echtzeitschleife auf diesem Rechner messen (wie cyclictest).</translation>
    </message>
    <message>
        <source>Also design this impulse shaper from the computed modes: %1.</source>
        <translation>Zusätzlich diesen Impulsformer aus den berechneten Moden entwerfen: %1.</translation>
    </message>
    <message>
        <source>--method: &apos;%1&apos; is not an impulse shaper (%2)</source>
        <translation>--method: &apos;%1&apos; ist kein Impulsformer (%2)</translation>
    </message>
    <message>
        <source>gain %1</source>
        <translation>Verstärkung %1</translation>
    </message>
    <message>
        <source>integrator</source>
        <translation>Integrator</translation>
    </message>
    <message>
        <source>real pole %1 rad/s</source>
        <translation>reeller Pol %1 rad/s</translation>
    </message>
    <message>
        <source>real zero %1 rad/s</source>
        <translation>reelle Nullstelle %1 rad/s</translation>
    </message>
    <message>
        <source>complex pole pair %1 rad/s, zeta %2</source>
        <translation>konjugiert komplexes Polpaar %1 rad/s, zeta %2</translation>
    </message>
    <message>
        <source>complex zero pair %1 rad/s, zeta %2</source>
        <translation>konjugiert komplexes Nullstellenpaar %1 rad/s, zeta %2</translation>
    </message>
    <message>
        <source>lead/lag zero %1, pole %2 rad/s</source>
        <translation>Lead/Lag Nullstelle %1, Pol %2 rad/s</translation>
    </message>
    <message>
        <source>notch %1 rad/s, zeta %2 / %3</source>
        <translation>Kerbfilter %1 rad/s, zeta %2 / %3</translation>
    </message>
    <message>
        <source>F&apos;s order (pole count, 0 to 8); default: the lowest of 0 to 4 that keeps the band.</source>
        <translation>Ordnung von F (Zahl der Pole, 0 bis 8); Standard: die niedrigste von 0 bis 4, die das Band einhält.</translation>
    </message>
    <message>
        <source>Write the design with the new F to FILE.</source>
        <translation>Den Entwurf mit dem neuen F in DATEI schreiben.</translation>
    </message>
    <message>
        <source>Shape the prefilter F automatically so that alpha &lt;= |F T_i| &lt;= beta for every plant of the family over each tracking spec&apos;s range, with G as it is. Exit status 1 when no F of the order keeps the band.</source>
        <translation>Das Vorfilter F automatisch so formen, dass alpha &lt;= |F T_i| &lt;= beta für jede Strecke der Familie im Bereich jeder Führungsvorgabe gilt, bei unverändertem G. Rückgabewert 1, wenn kein F dieser Ordnung das Band einhält.</translation>
    </message>
    <message>
        <source>Prefilter for &apos;%1&apos;: order %2 (%3)</source>
        <translation>Vorfilter für &apos;%1&apos;: Ordnung %2 (%3)</translation>
    </message>
    <message>
        <source>band margin %1 dB (the least distance of |F T_i| inside [alpha, beta] over the grid)</source>
        <translation>Bandreserve %1 dB (der kleinste Abstand von |F T_i| innerhalb von [alpha, beta] auf dem Gitter)</translation>
    </message>
    <message>
        <source>Structures tried (best band margin [dB]):</source>
        <translation>Versuchte Strukturen (beste Bandreserve [dB]):</translation>
    </message>
    <message>
        <source>Written to %1</source>
        <translation>Nach %1 geschrieben</translation>
    </message>
    <message>
        <source>F keeps every plant inside [alpha, beta].</source>
        <translation>F hält jede Strecke innerhalb von [alpha, beta].</translation>
    </message>
    <message>
        <source>No F of this order keeps every plant inside [alpha, beta]; this is the least violation.</source>
        <translation>Kein F dieser Ordnung hält jede Strecke innerhalb von [alpha, beta]; dies ist die kleinste Verletzung.</translation>
    </message>
    <message>
        <source>G&apos;s structure: i, z, p, cz, cp with counts (integrators, real zeros and poles, complex zero and pole pairs), e.g. z1p2; default: that of the design&apos;s G.</source>
        <translation>Struktur von G: i, z, p, cz, cp mit Anzahlen (Integratoren, reelle Null- und Polstellen, komplexe Nullstellen- und Polpaare), z. B. z1p2; Standard: die des G im Entwurf.</translation>
    </message>
    <message>
        <source>SPEC</source>
        <translation>STRUKTUR</translation>
    </message>
    <message>
        <source>Start from the design&apos;s G (local refinement only) instead of from scratch.</source>
        <translation>Vom G des Entwurfs ausgehen (nur lokale Verfeinerung) statt von vorn.</translation>
    </message>
    <message>
        <source>Keep the design&apos;s F instead of shaping a new one for the new G.</source>
        <translation>Das F des Entwurfs behalten, statt für das neue G ein neues zu formen.</translation>
    </message>
    <message>
        <source>Seed of the global stage (default 1).</source>
        <translation>Startwert der globalen Stufe (Standard 1).</translation>
    </message>
    <message>
        <source>Write the design with the new G (and F) to FILE.</source>
        <translation>Den Entwurf mit dem neuen G (und F) in DATEI schreiben.</translation>
    </message>
    <message>
        <source>Shape G automatically: the structure&apos;s G that meets every bound at every design frequency, keeps every plant stable and has the lowest high-frequency gain; then F for it. Exit status 1 when no feasible G was found.</source>
        <translation>G automatisch formen: das G der Struktur, das jede Schranke bei jeder Entwurfsfrequenz einhält, jede Strecke stabil hält und die kleinste Hochfrequenzverstärkung hat; danach F dazu. Rückgabewert 1, wenn kein zulässiges G gefunden wurde.</translation>
    </message>
    <message>
        <source>Loop shaping of &apos;%1&apos;, structure %2, %3</source>
        <translation>Loop-Shaping von &apos;%1&apos;, Struktur %2, %3</translation>
    </message>
    <message>
        <source>from the current G</source>
        <translation>vom aktuellen G aus</translation>
    </message>
    <message>
        <source>from scratch</source>
        <translation>von vorn</translation>
    </message>
    <message>
        <source>high-frequency gain lim |s^%1 G(s)|: %2 (%3 dB); the design&apos;s G before: %4 (%5 dB)</source>
        <translation>Hochfrequenzverstärkung lim |s^%1 G(s)|: %2 (%3 dB); das G des Entwurfs vorher: %4 (%5 dB)</translation>
    </message>
    <message>
        <source>worst margin against the bounds %1 dB over %2 constraint frequencies; slowest closed-loop pole %3 1/s</source>
        <translation>kleinste Reserve gegen die Schranken %1 dB über %2 Nebenbedingungsfrequenzen; langsamster Pol des geschlossenen Kreises %3 1/s</translation>
    </message>
    <message>
        <source>%1 evaluations in %2 s; first feasible G after %3 evaluations (%4 s)</source>
        <translation>%1 Auswertungen in %2 s; erstes zulässiges G nach %3 Auswertungen (%4 s)</translation>
    </message>
    <message>
        <source>(band margin %1 dB)</source>
        <translation>(Bandreserve %1 dB)</translation>
    </message>
    <message>
        <source>G meets every bound and keeps every plant stable.</source>
        <translation>G hält jede Schranke ein und jede Strecke stabil.</translation>
    </message>
    <message>
        <source>No feasible G found for this structure; this is the last point tried.</source>
        <translation>Kein zulässiges G für diese Struktur gefunden; dies ist der zuletzt versuchte Punkt.</translation>
    </message>
    <message>
        <source>usage: qft bounds|check|prefilter|shape --design FILE|builtin:pendulum [--json]</source>
        <translation>Aufruf: qft bounds|check|prefilter|shape --design DATEI|builtin:pendulum [--json]</translation>
    </message>
    <message>
        <source>unknown qft command &apos;%1&apos; (bounds, check, prefilter or shape)</source>
        <translation>unbekannter qft-Befehl &apos;%1&apos; (bounds, check, prefilter oder shape)</translation>
    </message>
    <message>
        <source>QFT design: bounds per frequency and phase, check over the plant family, automatic loop and prefilter shaping.</source>
        <translation>QFT-Entwurf: Schranken je Frequenz und Phase, Prüfung über die Streckenfamilie, automatisches Formen von Regler und Vorfilter.</translation>
    </message>
    <message>
        <source>Shaper method: %1 (any case).</source>
        <translation>Formermethode: %1 (Groß-/Kleinschreibung beliebig).</translation>
    </message>
    <message>
        <source>--db names the library for --record; give --record too (or use &apos;posicast-cli sessions --db&apos;)</source>
        <translation>--db nennt die Bibliothek für --record; geben Sie auch --record an (oder verwenden Sie &apos;posicast-cli sessions --db&apos;)</translation>
    </message>
    <message>
        <source>--adaptive needs a shaper (--shaper METHOD other than off)</source>
        <translation>--adaptive braucht einen Former (--shaper METHODE, nicht off)</translation>
    </message>
    <message>
        <source>%1 frames after them were not recorded.</source>
        <translation>Die %1 Frames danach wurden nicht aufgezeichnet.</translation>
    </message>
    <message>
        <source>Adaptation kept the last good shaper on %1 ticks (estimate at a guard limit) and refused a redesign on %2</source>
        <translation>Die Adaption behielt den letzten guten Former in %1 Takten (Schätzung an einer Schutzgrenze) und verweigerte einen Neuentwurf in %2</translation>
    </message>
    <message>
        <source>Timing: %1 ticks in %2 s wall (%3 x real time); step mean %4 us, max %5 us; frames dropped %6</source>
        <translation>Zeitverhalten: %1 Takte in %2 s Wanduhrzeit (%3-fache Echtzeit); Schritt Mittel %4 us, max %5 us; verworfene Frames %6</translation>
    </message>
    <message>
        <source>Pacing: %1%2</source>
        <translation>Taktung: %1%2</translation>
    </message>
    <message>
        <source>lateness</source>
        <translation>Verspätung</translation>
    </message>
    <message>
        <source>compute</source>
        <translation>Rechnen</translation>
    </message>
    <message>
        <source>exchange wait</source>
        <translation>Warten auf den Prüfstand</translation>
    </message>
    <message>
        <source>  %1: p50 %2 us, p99 %3 us, p99.9 %4 us, max %5 us</source>
        <translation>  %1: p50 %2 us, p99 %3 us, p99,9 %4 us, max %5 us</translation>
    </message>
    <message>
        <source>  missed deadlines %1, skipped ticks %2 (missed deadlines are skipped, the phase is kept)</source>
        <translation>  verpasste Termine %1, übersprungene Takte %2 (verpasste Termine werden übersprungen, die Phase bleibt)</translation>
    </message>
    <message>
        <source>The metrics cover the healthy part before the fault only: 0 to %1 s.</source>
        <translation>Die Kennwerte decken nur den fehlerfreien Teil vor dem Fehler ab: 0 bis %1 s.</translation>
    </message>
    <message>
        <source>whatif needs --shaper METHOD (%1)</source>
        <translation>whatif braucht --shaper METHODE (%1)</translation>
    </message>
    <message>
        <source>%1 chunks ok (%2 recorded without checksums: lengths and min/max checked)</source>
        <translation>%1 Blöcke in Ordnung (%2 ohne Prüfsumme aufgezeichnet: Längen und Min/Max geprüft)</translation>
    </message>
    <message>
        <source>%1 chunks ok</source>
        <translation>%1 Blöcke in Ordnung</translation>
    </message>
    <message>
        <source>Session %1: DAMAGED</source>
        <translation>Sitzung %1: BESCHÄDIGT</translation>
    </message>
    <message>
        <source>whatif: the shaper to re-run with (%1).</source>
        <translation>whatif: der Former für die Wiederholung (%1).</translation>
    </message>
    <message>
        <source>Lists, shows, exports, deletes, verifies and re-runs (what if) recorded sessions.
  sessions list [--search TEXT]
  sessions show ID
  sessions export ID --format csv|mat --out FILE
  sessions delete ID
  sessions verify [ID]
  sessions whatif ID --shaper METHOD [--adaptive|--no-adaptive] [--modes model|paper] [--record]
  sessions publish ID|--all --server URL; list, show, export, whatif --server URL: the lab library</source>
        <translation>Listet, zeigt, exportiert, löscht, prüft und rechnet aufgezeichnete Sitzungen neu (was wäre wenn).
  sessions list [--search TEXT]
  sessions show ID
  sessions export ID --format csv|mat --out DATEI
  sessions delete ID
  sessions verify [ID]
  sessions whatif ID --shaper METHODE [--adaptive|--no-adaptive] [--modes model|paper] [--record]
  sessions publish ID|--all --server URL; list, show, export, whatif --server URL: die Laborbibliothek</translation>
    </message>
    <message>
        <source>say what to do: list, show, export, delete, verify or whatif</source>
        <translation>sagen Sie, was zu tun ist: list, show, export, delete, verify oder whatif</translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (list, show, export, delete, verify or whatif)</source>
        <translation>unbekannte Aktion &apos;%1&apos; (list, show, export, delete, verify oder whatif)</translation>
    </message>
    <message>
        <source>List, show, export (CSV, MAT), delete, verify or re-run (what if) recorded sessions.</source>
        <translation>Aufgezeichnete Sitzungen auflisten, zeigen, exportieren (CSV, MAT), löschen, prüfen oder neu rechnen (was wäre wenn).</translation>
    </message>
    <message>
        <source>Design an impulse shaper (any of the registry&apos;s) for one or more modes.</source>
        <translation>Einen Impulsformer (beliebig aus dem Register) für eine oder mehrere Moden entwerfen.</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not one of %3</source>
        <translation>%1: &apos;%2&apos; ist keine der Methoden %3</translation>
    </message>
    <message>
        <source>%1 with these options: %2</source>
        <translation>%1 mit diesen Optionen: %2</translation>
    </message>
    <message>
        <source>Rig file or built-in name (pendulum, arm).</source>
        <translation>Prüfstandsdatei oder eingebauter Name (pendulum, arm).</translation>
    </message>
    <message>
        <source>Samples of the family (default 200).</source>
        <translation>Stichproben der Familie (Vorgabe 200).</translation>
    </message>
    <message>
        <source>Seed of the Latin hypercube (default 1).</source>
        <translation>Startwert des Latin Hypercube (Vorgabe 1).</translation>
    </message>
    <message>
        <source>Tolerable residual vibration V_tol of the recommendation and of SI (default 0.05).</source>
        <translation>Tolerierbare Restschwingung V_tol der Empfehlung und des SI (Vorgabe 0,05).</translation>
    </message>
    <message>
        <source>Residual vibration: the largest over each sample&apos;s first K closed-loop modes (default 1).</source>
        <translation>Restschwingung: die größte über die ersten K Moden des geschlossenen Kreises jeder Stichprobe (Vorgabe 1).</translation>
    </message>
    <message>
        <source>Also run the experiment on every sample (full nonlinear model).</source>
        <translation>Zusätzlich das Experiment auf jeder Stichprobe ausführen (volles nichtlineares Modell).</translation>
    </message>
    <message>
        <source>Experiment file or built-in name for --nonlinear (default: pendulum-square-zvd on the pendulum, arm-adaptive-zv on the arm).</source>
        <translation>Experimentdatei oder eingebauter Name für --nonlinear (Vorgabe: pendulum-square-zvd beim Pendel, arm-adaptive-zv beim Arm).</translation>
    </message>
    <message>
        <source>Threads (default: every core).</source>
        <translation>Threads (Vorgabe: alle Kerne).</translation>
    </message>
    <message>
        <source>Monte-Carlo over the rig&apos;s uncertain parameters: how each shaper holds up over the family.</source>
        <translation>Monte-Carlo über die unsicheren Parameter des Prüfstands: wie sich jeder Shaper über die Familie hält.</translation>
    </message>
    <message>
        <source>--experiment names the run of --nonlinear; give --nonlinear too</source>
        <translation>--experiment benennt den Lauf von --nonlinear; auch --nonlinear angeben</translation>
    </message>
    <message>
        <source>%1: %2 samples (Latin hypercube, seed %3) on %4 threads over:</source>
        <translation>%1: %2 Stichproben (Latin Hypercube, Startwert %3) auf %4 Threads über:</translation>
    </message>
    <message>
        <source>Closed-loop modes (nominal; median, range over the family):</source>
        <translation>Moden des geschlossenen Kreises (nominal; Median, Bereich über die Familie):</translation>
    </message>
    <message>
        <source>  mode %1: ωn %2 rad/s (%3, %4 .. %5), ζ %6 (%7, %8 .. %9)</source>
        <translation>  Mode %1: ωn %2 rad/s (%3, %4 .. %5), ζ %6 (%7, %8 .. %9)</translation>
    </message>
    <message>
        <source>Residual vibration over the first %1 mode(s) [%]; settling time (3 %) of the run [s]:</source>
        <translation>Restschwingung über die ersten %1 Mode(n) [%]; Einschwingzeit (3 %) des Laufs [s]:</translation>
    </message>
    <message>
        <source>shaper</source>
        <translation>Shaper</translation>
    </message>
    <message>
        <source>duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
    <message>
        <source>V median</source>
        <translation>V Median</translation>
    </message>
    <message>
        <source>V p95</source>
        <translation>V p95</translation>
    </message>
    <message>
        <source>V worst</source>
        <translation>V schlechtest</translation>
    </message>
    <message>
        <source>Ts median</source>
        <translation>Ts Median</translation>
    </message>
    <message>
        <source>Ts p95</source>
        <translation>Ts p95</translation>
    </message>
    <message>
        <source>Ts worst</source>
        <translation>Ts schlechtest</translation>
    </message>
    <message>
        <source>  %1: worst residual vibration at %2</source>
        <translation>  %1: größte Restschwingung bei %2</translation>
    </message>
    <message>
        <source>Recommended: %1, the shortest shaper whose p95 residual vibration (%2 %) stays under %3 %; it delays the reference by %4 s.</source>
        <translation>Empfohlen: %1, der kürzeste Shaper, dessen p95-Restschwingung (%2 %) unter %3 % bleibt; er verzögert die Führungsgröße um %4 s.</translation>
    </message>
    <message>
        <source>No shaper studied keeps the p95 residual vibration under %1 %; try si or a wider V_tol.</source>
        <translation>Kein untersuchter Shaper hält die p95-Restschwingung unter %1 %; si oder ein größeres V_tol versuchen.</translation>
    </message>
    <message>
        <source>Monte-Carlo over the rig&apos;s uncertain parameters: shapers over the family, and the shortest that holds.</source>
        <translation>Monte-Carlo über die unsicheren Parameter des Prüfstands: Shaper über die Familie und der kürzeste, der hält.</translation>
    </message>
    <message>
        <source>  band %1: ω = %2 to %3 rad/s, ζ = %4 to %5, worst residual vibration %6 %</source>
        <translation>  Band %1: ω = %2 bis %3 rad/s, ζ = %4 bis %5, größte Restschwingung %6 %</translation>
    </message>
    <message>
        <source>  insensitivity I = %1 (band ωn ± %2 %)</source>
        <translation>  Unempfindlichkeit I = %1 (Band ωn ± %2 %)</translation>
    </message>
    <message>
        <source>--method: &apos;%1&apos; is not METHOD[:MODES] (e.g. zvd or zvd:3)</source>
        <translation>--method: &apos;%1&apos; ist nicht METHODE[:MODEN] (z. B. zvd oder zvd:3)</translation>
    </message>
    <message>
        <source>--excitation: &apos;%1&apos; is not sweep, multisine or pulses</source>
        <translation>--excitation: &apos;%1&apos; ist weder sweep noch multisine noch pulses</translation>
    </message>
    <message>
        <source>sweep (default), multisine or pulses.</source>
        <translation>sweep (Vorgabe), multisine oder pulses.</translation>
    </message>
    <message>
        <source>KIND</source>
        <translation>ART</translation>
    </message>
    <message>
        <source>Lower end of the band [Hz] (default 0.2).</source>
        <translation>Untere Grenze des Bands [Hz] (Vorgabe 0,2).</translation>
    </message>
    <message>
        <source>Length of the excitation [s] (default 60).</source>
        <translation>Dauer der Anregung [s] (Vorgabe 60).</translation>
    </message>
    <message>
        <source>Peak of the excitation about zero [reference unit] (default 0.1).</source>
        <translation>Scheitelwert der Anregung um null [Einheit der Führungsgröße] (Vorgabe 0,1).</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>The most modes the fit tries (default 6).</source>
        <translation>Höchstzahl der Moden, die die Anpassung versucht (Vorgabe 6).</translation>
    </message>
    <message>
        <source>Excite a rig over a band, identify its modes (with uncertainties) and rank the shapers for it.</source>
        <translation>Einen Prüfstand über ein Band anregen, seine Moden (mit Unsicherheiten) identifizieren und die Former dafür reihen.</translation>
    </message>
    <message>
        <source>excitation: %1</source>
        <translation>Anregung: %1</translation>
    </message>
    <message>
        <source>Rig %1: %2 excitation, %3 to %4 Hz, %5 s, amplitude %6; reference r to acceleration acc</source>
        <translation>Prüfstand %1: Anregung %2, %3 bis %4 Hz, %5 s, Amplitude %6; Führungsgröße r auf Beschleunigung acc</translation>
    </message>
    <message>
        <source>Excite a rig, identify its modes and rank the shapers for it.</source>
        <translation>Einen Prüfstand anregen, seine Moden identifizieren und die Former dafür reihen.</translation>
    </message>
    <message>
        <source>session %1</source>
        <translation>Sitzung %1</translation>
    </message>
    <message>
        <source>%1: cannot be read (%2)</source>
        <translation>%1: nicht lesbar (%2)</translation>
    </message>
    <message>
        <source>%1: no column &apos;%2&apos;</source>
        <translation>%1: keine Spalte &apos;%2&apos;</translation>
    </message>
    <message>
        <source>%1: no time column (t or time [s]); give the sample rate with --rate</source>
        <translation>%1: keine Zeitspalte (t oder time [s]); geben Sie die Abtastrate mit --rate an</translation>
    </message>
    <message>
        <source>%1: line %2, column %3: not a number</source>
        <translation>%1: Zeile %2, Spalte %3: keine Zahl</translation>
    </message>
    <message>
        <source>%1: the time column does not increase</source>
        <translation>%1: die Zeitspalte steigt nicht an</translation>
    </message>
    <message>
        <source>A recorded session.</source>
        <translation>Eine aufgezeichnete Sitzung.</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>A CSV file with a header line of column names.</source>
        <translation>Eine CSV-Datei mit einer Kopfzeile aus Spaltennamen.</translation>
    </message>
    <message>
        <source>The input signal or column (default r_shaped).</source>
        <translation>Das Eingangssignal oder die Eingangsspalte (Vorgabe r_shaped).</translation>
    </message>
    <message>
        <source>The output signal or column (default acc).</source>
        <translation>Das Ausgangssignal oder die Ausgangsspalte (Vorgabe acc).</translation>
    </message>
    <message>
        <source>Sample rate of the CSV [Hz] (default: from its t or time column).</source>
        <translation>Abtastrate der CSV-Datei [Hz] (Vorgabe: aus ihrer Spalte t oder time).</translation>
    </message>
    <message>
        <source>Identify the modes from a recorded session or a CSV file and rank the shapers.</source>
        <translation>Die Moden aus einer aufgezeichneten Sitzung oder einer CSV-Datei identifizieren und die Former reihen.</translation>
    </message>
    <message>
        <source>give either --session ID or --csv FILE</source>
        <translation>geben Sie entweder --session ID oder --csv DATEI an</translation>
    </message>
    <message>
        <source>%1: %2 to %3, %4 samples at %5 Hz</source>
        <translation>%1: %2 auf %3, %4 Abtastwerte bei %5 Hz</translation>
    </message>
    <message>
        <source>--from %1 --to %2: the band must satisfy 0 &lt;= from &lt; to [Hz]</source>
        <translation>--from %1 --to %2: für das Band muss 0 &lt;= from &lt; to gelten [Hz]</translation>
    </message>
    <message>
        <source>--max-modes %1: must be in [1, 20]</source>
        <translation>--max-modes %1: muss in [1, 20] liegen</translation>
    </message>
    <message>
        <source>cannot identify: %1</source>
        <translation>Identifikation nicht möglich: %1</translation>
    </message>
    <message>
        <source>Welch: %1 segments of %2 s (resolution %3 Hz); fit: %4 pole pairs on %5 points, normalised error %6</source>
        <translation>Welch: %1 Abschnitte zu %2 s (Auflösung %3 Hz); Anpassung: %4 Polpaare auf %5 Punkten, normierter Fehler %6</translation>
    </message>
    <message>
        <source>Identified modes:</source>
        <translation>Identifizierte Moden:</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>half-power zeta %1</source>
        <translation>Halbwertsbreiten-zeta %1</translation>
    </message>
    <message>
        <source>Shapers, best first:</source>
        <translation>Former, der beste zuerst:</translation>
    </message>
    <message>
        <source>arm, pendulum, a rig file or serial:PATH.</source>
        <translation>arm, pendulum, eine Prüfstandsdatei oder serial:PFAD.</translation>
    </message>
    <message>
        <source>%1 frames of the excitation were lost: an identification needs every sample</source>
        <translation>%1 Datensätze der Anregung gingen verloren: eine Identifikation braucht jeden Abtastwert</translation>
    </message>
    <message>
        <source>Baud rate of a serial rig (default 921600).</source>
        <translation>Baudrate eines seriellen Prüfstands (Standard 921600).</translation>
    </message>
    <message>
        <source>A serial line silent this long is a fault [s] (default: the rig&apos;s).</source>
        <translation>Eine so lange stumme serielle Leitung ist ein Fehler [s] (Standard: der Wert des Prüfstands).</translation>
    </message>
    <message>
        <source>The model a serial rig is designed from: arm, pendulum or a rig file (default: the name the rig announces).</source>
        <translation>Das Modell, nach dem ein serieller Prüfstand ausgelegt wird: arm, pendulum oder eine Prüfstandsdatei (Standard: der Name, den der Prüfstand meldet).</translation>
    </message>
    <message>
        <source>%1 on rig %2: %3</source>
        <translation>%1 auf Prüfstand %2: %3</translation>
    </message>
    <message>
        <source>Lower end of the band [Hz] (default: a recorded calibration&apos;s own, else 0.2).</source>
        <translation>Untere Grenze des Bandes [Hz] (Vorgabe: das einer aufgezeichneten Kalibrierung, sonst 0.2).</translation>
    </message>
    <message>
        <source>record the run (--record), then posicast-cli identify --session ID</source>
        <translation>den Lauf aufzeichnen (--record), dann posicast-cli identify --session ID</translation>
    </message>
    <message>
        <source>No steps: the reference is an excitation (%1), and overshoot, settling and residual RMS do not apply to it. What applies is its identification: %2</source>
        <translation>Keine Sprünge: der Sollwert ist eine Anregung (%1), und Überschwingen, Einschwingen und Rest-Effektivwert gelten für sie nicht. Was gilt, ist ihre Identifikation: %2</translation>
    </message>
    <message>
        <source>session %1&apos;s reference is an excitation (%2): a what-if compares the responses to its steps, and an excitation has none. Its identification ranks what each shaper leaves of the measured modes: posicast-cli identify --session %1%3</source>
        <translation>Der Sollwert von Sitzung %1 ist eine Anregung (%2): ein Was-wäre-wenn vergleicht die Antworten auf ihre Sprünge, und eine Anregung hat keine. Ihre Identifikation ordnet, was jeder Former von den gemessenen Moden übrig lässt: posicast-cli identify --session %1%3</translation>
    </message>
    <message>
        <source>  RMS acceleration over the session: %1 %2</source>
        <translation>  RMS-Beschleunigung über die Sitzung: %1 %2</translation>
    </message>
    <message>
        <source>%1: nothing was identified</source>
        <translation>%1: nichts wurde identifiziert</translation>
    </message>
    <message>
        <source>After the run: %1.</source>
        <translation>Nach dem Lauf: %1.</translation>
    </message>
    <message>
        <source>the rig faulted at %1 s: %2</source>
        <translation>der Prüfstand geriet bei %1 s in einen Fehler: %2</translation>
    </message>
    <message>
        <source>interrupted by %1 at %2 s</source>
        <translation>unterbrochen durch %1 bei %2 s</translation>
    </message>
    <message>
        <source>%1 at %2 s</source>
        <translation>%1 bei %2 s</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <source>%1. Nothing was changed.</source>
        <translation>%1. Nichts wurde geändert.</translation>
    </message>
    <message>
        <source>--sslmode: &apos;%1&apos; is not one of %2 (or &apos;&apos; for the default)</source>
        <translation>--sslmode: &apos;%1&apos; ist keiner von %2 (oder &apos;&apos; für die Voreinstellung)</translation>
    </message>
    <message>
        <source>config: the TLS asked of the server (libpq&apos;s sslmode; &apos;&apos; for the default: PGSSLMODE, else verify-full for a server on the network).</source>
        <translation>config: das vom Server verlangte TLS (sslmode von libpq; &apos;&apos; für die Voreinstellung: PGSSLMODE, sonst verify-full für einen Server im Netz).</translation>
    </message>
    <message>
        <source>MODE</source>
        <translation>MODUS</translation>
    </message>
    <message>
        <source>config: the certificate of the CA that signed the server&apos;s (&apos;&apos; for libpq&apos;s default, ~/.postgresql/root.crt).</source>
        <translation>config: das Zertifikat der CA, die das des Servers signiert hat (&apos;&apos; für die Voreinstellung von libpq, ~/.postgresql/root.crt).</translation>
    </message>
    <message>
        <source>--sslrootcert: cannot read the file &apos;%1&apos;</source>
        <translation>--sslrootcert: die Datei &apos;%1&apos; ist nicht lesbar</translation>
    </message>
    <message>
        <source>%1: schema %2, this bench publishes as &apos;%3&apos; (the role it logged in as), %4 (sslmode=%5: %6)</source>
        <translation>%1: Schema %2, dieser Messplatz veröffentlicht als &apos;%3&apos; (die Rolle, mit der er sich angemeldet hat), %4 (sslmode=%5: %6)</translation>
    </message>
    <message>
        <source>Session %1 was not published: %2</source>
        <translation>Sitzung %1 wurde nicht veröffentlicht: %2</translation>
    </message>
    <message>
        <source>--limit: %1 is not in 1..%2</source>
        <translation>--limit: %1 liegt nicht in 1..%2</translation>
    </message>
    <message>
        <source>--offset: %1 is below 0</source>
        <translation>--offset: %1 ist kleiner als 0</translation>
    </message>
    <message>
        <source>Sessions %1 to %2 of %3; the next ones: --offset %4</source>
        <translation>Sitzungen %1 bis %2 von %3; die nächsten: --offset %4</translation>
    </message>
    <message>
        <source>Sessions %1 to %2 of %3</source>
        <translation>Sitzungen %1 bis %2 von %3</translation>
    </message>
    <message>
        <source>list: at most N sessions, newest first (default 1000).</source>
        <translation>list: höchstens N Sitzungen, die neuesten zuerst (Voreinstellung 1000).</translation>
    </message>
    <message>
        <source>list: skip the first N sessions (the next page).</source>
        <translation>list: die ersten N Sitzungen überspringen (die nächste Seite).</translation>
    </message>
    <message>
        <source>Sessions on the lab server.
  sessions publish ID|--all [--server URL] [--db FILE] [--user NAME]
  sessions list --server URL [--bench B] [--user U] [--rig R] [--tag T] [--method M] [--since DATE] [--until DATE]
                [--limit N] [--offset N]
  sessions show ID --server URL
  sessions export|whatif ID --server URL ... (as for local sessions)</source>
        <translation>Sitzungen auf dem Laborserver.
  sessions publish ID|--all [--server URL] [--db DATEI] [--user NAME]
  sessions list --server URL [--bench B] [--user U] [--rig R] [--tag T] [--method M] [--since DATUM] [--until DATUM]
                [--limit N] [--offset N]
  sessions show ID --server URL
  sessions export|whatif ID --server URL ... (wie für lokale Sitzungen)</translation>
    </message>
    <message>
        <source>Session %1 is being published to %2 by another publisher at this moment</source>
        <translation>Sitzung %1 wird gerade von einem anderen Veröffentlicher nach %2 veröffentlicht</translation>
    </message>
    <message>
        <source>lab cache: say status or clear</source>
        <translation>lab cache: status oder clear?</translation>
    </message>
    <message>
        <source>lab cache: unknown action &apos;%1&apos; (status or clear)</source>
        <translation>lab cache: unbekannte Aktion &apos;%1&apos; (status oder clear)</translation>
    </message>
    <message>
        <source>cannot remove &apos;%1&apos;</source>
        <translation>&apos;%1&apos; lässt sich nicht entfernen</translation>
    </message>
    <message>
        <source>There is no lab cache at %1</source>
        <translation>Unter %1 gibt es keinen Laborcache</translation>
    </message>
    <message>
        <source>Removed the lab cache %1 (%2 sessions, %3 MB); sessions are fetched again when opened</source>
        <translation>Laborcache %1 entfernt (%2 Sitzungen, %3 MB); Sitzungen werden beim Öffnen wieder geholt</translation>
    </message>
    <message>
        <source>The lab cache %1 holds %2 sessions, %3 MB</source>
        <translation>Der Laborcache %1 enthält %2 Sitzungen, %3 MB</translation>
    </message>
    <message>
        <source>cache: the lab cache (default: the one the workbench and the CLI use).</source>
        <translation>cache: der Laborcache (Voreinstellung: der von Workbench und CLI benutzte).</translation>
    </message>
    <message>
        <source>The lab library on a PostgreSQL server.
  lab init --server URL     create or migrate the schema (as the server&apos;s administrator)
  lab status [--server URL] the server, this bench&apos;s role, TLS, the sessions per bench
  lab config [--host HOST --port PORT --database NAME --user ROLE --sslmode MODE --sslrootcert FILE]
                            the stored connection
  lab cache status|clear [--cache FILE]  the local copies of server sessions
Passwords come from ~/.pgpass or PGPASSWORD; Posicast never stores them.</source>
        <translation>Die Laborbibliothek auf einem PostgreSQL-Server.
  lab init --server URL     Schema anlegen oder migrieren (als Administrator des Servers)
  lab status [--server URL] der Server, die Rolle dieses Messplatzes, TLS, die Sitzungen je Messplatz
  lab config [--host HOST --port PORT --database NAME --user ROLE --sslmode MODE --sslrootcert FILE]
                            die gespeicherte Verbindung
  lab cache status|clear [--cache FILE]  die lokalen Kopien von Serversitzungen
Passwörter kommen aus ~/.pgpass oder PGPASSWORD; Posicast speichert sie nie.</translation>
    </message>
    <message>
        <source>say what to do: init, status, config or cache</source>
        <translation>was tun? init, status, config oder cache</translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (init, status, config or cache)</source>
        <translation>unbekannte Aktion &apos;%1&apos; (init, status, config oder cache)</translation>
    </message>
    <message>
        <source>%1%2: the value is empty</source>
        <translation>%1%2: der Wert ist leer</translation>
    </message>
    <message>
        <source>--rate is the sample rate of a CSV file; a session records its own</source>
        <translation>--rate ist die Abtastrate einer CSV-Datei; eine Sitzung zeichnet ihre eigene auf</translation>
    </message>
    <message>
        <source>say what to do: bounds, check, prefilter or shape (%1)</source>
        <translation>sagen, was zu tun ist: bounds, check, prefilter oder shape (%1)</translation>
    </message>
    <message>
        <source>--method %1: the rig has %2 nominal modes to design for</source>
        <translation>--method %1: der Prüfstand hat %2 nominelle Moden für den Entwurf</translation>
    </message>
    <message>
        <source>A shaper to study, METHOD[:MODES] (%1; MODES: the first nominal modes it is designed for, default 1, at most the rig&apos;s; repeatable; default zv, zvd, ei, si and zvd on all modes).</source>
        <translation>Ein zu untersuchender Shaper, METHODE[:MODEN] (%1; MODEN: die ersten nominellen Moden, für die er entworfen wird, Vorgabe 1, höchstens die des Prüfstands; wiederholbar; Vorgabe zv, zvd, ei, si und zvd auf allen Moden).</translation>
    </message>
    <message>
        <source>--frames: &apos;%1&apos; is a folder; give a file name</source>
        <translation>--frames: &apos;%1&apos; ist ein Ordner; einen Dateinamen angeben</translation>
    </message>
    <message>
        <source>Usage: posicast-cli [--lang CODE] [--check] COMMAND [OPTIONS]
       posicast-cli --version | --help

--check: check COMMAND&apos;s options and the files they name, then stop: nothing is run, written or connected to.

Commands:
</source>
        <translation>Aufruf: posicast-cli [--lang CODE] [--check] BEFEHL [OPTIONEN]
       posicast-cli --version | --help

--check: die Optionen von BEFEHL und die Dateien, die sie nennen, prüfen und dann aufhören: nichts wird ausgeführt, geschrieben oder verbunden.

Befehle:
</translation>
    </message>
    <message>
        <source>posicast-cli: --check needs a command (posicast-cli --check COMMAND [OPTIONS])</source>
        <translation>posicast-cli: --check braucht einen Befehl (posicast-cli --check BEFEHL [OPTIONEN])</translation>
    </message>
    <message>
        <source>posicast-cli: %1 takes no argument (&apos;%2&apos;); for a command&apos;s help: posicast-cli COMMAND --help</source>
        <translation>posicast-cli: %1 nimmt kein Argument (&apos;%2&apos;); die Hilfe eines Befehls: posicast-cli BEFEHL --help</translation>
    </message>
    <message>
        <source>posicast-cli: --version takes no argument (&apos;%1&apos;)</source>
        <translation>posicast-cli: --version nimmt kein Argument (&apos;%1&apos;)</translation>
    </message>
    <message>
        <source>posicast-cli %1: the options and the files they name are valid; nothing was run</source>
        <translation>posicast-cli %1: die Optionen und die Dateien, die sie nennen, sind gültig; nichts wurde ausgeführt</translation>
    </message>
    <message>
        <source>posicast-cli: --lang %1: no such language here (%2)</source>
        <translation>posicast-cli: --lang %1: diese Sprache gibt es hier nicht (%2)</translation>
    </message>
    <message>
        <source>Upper end of the band [Hz], at most 0.45 of the sample rate (default: a recorded calibration&apos;s own, else 50, cut there).</source>
        <translation>Obere Grenze des Bandes [Hz], höchstens 0,45 der Abtastrate (Vorgabe: das eigene einer aufgezeichneten Kalibrierung, sonst 50, dort abgeschnitten).</translation>
    </message>
    <message>
        <source>Upper end of the band [Hz], at most 0.45 of the sample rate (default 50, cut there).</source>
        <translation>Obere Grenze des Bandes [Hz], höchstens 0,45 der Abtastrate (Vorgabe 50, dort abgeschnitten).</translation>
    </message>
    <message>
        <source>--to: %1 Hz is above %2 Hz, 0.45 of the sample rate (%3 Hz)</source>
        <translation>--to: %1 Hz liegt über %2 Hz, 0,45 der Abtastrate (%3 Hz)</translation>
    </message>
    <message>
        <source>--server: the value is empty</source>
        <translation>--server: der Wert ist leer</translation>
    </message>
    <message>
        <source>Library %1: ok (integrity check)</source>
        <translation>Bibliothek %1: in Ordnung (Integritätsprüfung)</translation>
    </message>
    <message>
        <source>Library %1: DAMAGED</source>
        <translation>Bibliothek %1: BESCHÄDIGT</translation>
    </message>
    <message>
        <source>session %1 was not deleted: %2</source>
        <translation>Sitzung %1 wurde nicht gelöscht: %2</translation>
    </message>
</context>
<context>
    <name>posicast::cli::RealTimeOptions</name>
    <message>
        <source>Real-time scheduling: fifo (SCHED_FIFO when permitted, else the best nice value) or other (default fifo).</source>
        <translation>Echtzeit-Scheduling: fifo (SCHED_FIFO, wenn erlaubt, sonst der beste nice-Wert) oder other (Vorgabe fifo).</translation>
    </message>
    <message>
        <source>POLICY</source>
        <translation>STRATEGIE</translation>
    </message>
    <message>
        <source>SCHED_FIFO priority of the worker, 1 to 99 (default 80; the serial I/O thread runs one above).</source>
        <translation>SCHED_FIFO-Priorität des Workers, 1 bis 99 (Vorgabe 80; der serielle E/A-Thread läuft eine darüber).</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Pin the worker to this CPU (default: any).</source>
        <translation>Den Worker an diese CPU binden (Vorgabe: beliebig).</translation>
    </message>
    <message>
        <source>Busy-wait this long before each deadline instead of sleeping [us] (default 0: off).</source>
        <translation>So lange vor jedem Termin aktiv warten statt zu schlafen [us] (Vorgabe 0: aus).</translation>
    </message>
    <message>
        <source>US</source>
        <translation>US</translation>
    </message>
    <message>
        <source>Do not lock the process&apos;s memory (mlockall).</source>
        <translation>Den Speicher des Prozesses nicht sperren (mlockall).</translation>
    </message>
    <message>
        <source>--policy: &apos;%1&apos; is not fifo or other</source>
        <translation>--policy: &apos;%1&apos; ist weder fifo noch other</translation>
    </message>
    <message>
        <source>Do not ask the kernel for 0 us CPU wake-up latency (/dev/cpu_dma_latency) while the loop runs.</source>
        <translation>Den Kernel nicht um 0 us Aufwachlatenz der CPUs bitten (/dev/cpu_dma_latency), solange die Schleife läuft.</translation>
    </message>
</context>
<context>
    <name>posicast::cli::ShaperOptions</name>
    <message>
        <source>A mode to shape for: natural frequency [rad/s] and damping ratio, e.g. 12.5,0.05 (repeatable).</source>
        <translation>Eine zu formende Mode: Eigenfrequenz [rad/s] und Dämpfungsgrad, z. B. 12.5,0.05 (wiederholbar).</translation>
    </message>
    <message>
        <source>--mode WN,ZETA is required (natural frequency in rad/s, damping ratio)</source>
        <translation>--mode WN,ZETA ist erforderlich (Eigenfrequenz in rad/s, Dämpfungsgrad)</translation>
    </message>
    <message>
        <source>Shaper method: %1 (any case).</source>
        <translation>Formermethode: %1 (Groß-/Kleinschreibung beliebig).</translation>
    </message>
    <message>
        <source>--method is required (%1)</source>
        <translation>--method ist erforderlich (%1)</translation>
    </message>
    <message>
        <source>--method: &apos;%1&apos; is not an impulse shaper (%2)</source>
        <translation>--method: &apos;%1&apos; ist kein Impulsformer (%2)</translation>
    </message>
    <message>
        <source>--vtol applies to the EI shapers only, not to %1</source>
        <translation>--vtol gilt nur für die EI-Former, nicht für %1</translation>
    </message>
    <message>
        <source>Tolerable vibration V of the EI and SI shapers, %1 to %2 (default %3).</source>
        <translation>Tolerierbare Schwingung V der EI- und SI-Former, %1 bis %2 (Vorgabe %3).</translation>
    </message>
    <message>
        <source>SI: relative width I of the band around each mode, WN (1 - I/2) to WN (1 + I/2), %1 to %2 (default %3).</source>
        <translation>SI: relative Breite I des Bandes um jede Mode, WN (1 - I/2) bis WN (1 + I/2), %1 bis %2 (Vorgabe %3).</translation>
    </message>
    <message>
        <source>SI: a band to keep V under, W0,W1 [rad/s] with optional damping Z0 or range Z0,Z1 (default 0; repeatable, all bands designed together).</source>
        <translation>SI: ein Band, in dem V darunter bleiben soll, W0,W1 [rad/s] mit optionaler Dämpfung Z0 oder Bereich Z0,Z1 (Vorgabe 0; wiederholbar, alle Bänder gemeinsam entworfen).</translation>
    </message>
    <message>
        <source>--width applies to the SI shaper only, not to %1</source>
        <translation>--width gilt nur für den SI-Shaper, nicht für %1</translation>
    </message>
    <message>
        <source>--band applies to the SI shaper only, not to %1</source>
        <translation>--band gilt nur für den SI-Shaper, nicht für %1</translation>
    </message>
    <message>
        <source>--band replaces --mode and --width; give either bands or modes</source>
        <translation>--band ersetzt --mode und --width; entweder Bänder oder Moden angeben</translation>
    </message>
    <message>
        <source>--band: &apos;%1&apos; is not W0,W1[,Z0[,Z1]] (e.g. 10,14 or 10,14,0.05)</source>
        <translation>--band: &apos;%1&apos; ist nicht W0,W1[,Z0[,Z1]] (z. B. 10,14 oder 10,14,0.05)</translation>
    </message>
    <message>
        <source>--mode WN,ZETA or --band W0,W1 is required for SI</source>
        <translation>--mode WN,ZETA oder --band W0,W1 ist für SI erforderlich</translation>
    </message>
</context>
<context>
    <name>posicast::control</name>
    <message>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <source>ZV / delayed input</source>
        <translation>ZV / verzögerter Eingang</translation>
    </message>
    <message>
        <source>ZVD</source>
        <translation>ZVD</translation>
    </message>
    <message>
        <source>ZVDD</source>
        <translation>ZVDD</translation>
    </message>
    <message>
        <source>EI (extra insensitive)</source>
        <translation>EI (besonders unempfindlich)</translation>
    </message>
    <message>
        <source>Pole/zero cancellation</source>
        <translation>Pol-/Nullstellenkompensation</translation>
    </message>
    <message>
        <source>SI (specified insensitivity)</source>
        <translation>SI (vorgegebene Unempfindlichkeit)</translation>
    </message>
    <message>
        <source>MZV (modified ZV)</source>
        <translation>MZV (modifizierter ZV)</translation>
    </message>
    <message>
        <source>2-hump EI</source>
        <translation>EI mit 2 Höckern</translation>
    </message>
    <message>
        <source>3-hump EI</source>
        <translation>EI mit 3 Höckern</translation>
    </message>
</context>
<context>
    <name>posicast::engine</name>
    <message>
        <source>needs a nonzero leading coefficient (descending powers of s)</source>
        <translation>braucht einen von null verschiedenen führenden Koeffizienten (absteigende Potenzen von s)</translation>
    </message>
    <message>
        <source>must not be longer than the denominator (a proper transfer function)</source>
        <translation>darf nicht länger als der Nenner sein (eine eigentliche Übertragungsfunktion)</translation>
    </message>
    <message>
        <source>order above %1</source>
        <translation>Ordnung über %1</translation>
    </message>
    <message>
        <source>a square wave needs amplitude and periodS</source>
        <translation>ein Rechtecksignal braucht amplitude und periodS</translation>
    </message>
    <message>
        <source>must be a pair [time_s, value]</source>
        <translation>muss ein Paar [Zeit_s, Wert] sein</translation>
    </message>
    <message>
        <source>the arm closes its own loop (PD): it takes no prefilter or controller</source>
        <translation>der Arm schließt seinen eigenen Kreis (PD): er nimmt kein Vorfilter und keinen Regler</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not one of arm, pendulum</source>
        <translation>&apos;%1&apos; ist keines von arm, pendulum</translation>
    </message>
    <message>
        <source>%1: shaper.modes: the seed gives no modes for this rig; use &quot;model&quot; or a list</source>
        <translation>%1: shaper.modes: die Vorlage gibt für diesen Prüfstand keine Moden an; &quot;model&quot; oder eine Liste verwenden</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not one of %2</source>
        <translation>&apos;%1&apos; ist keiner von %2</translation>
    </message>
    <message>
        <source>must not be negative (got %1)</source>
        <translation>darf nicht negativ sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>must be an object {name, min, max, nominal}</source>
        <translation>muss ein Objekt {name, min, max, nominal} sein</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an uncertain parameter of this rig (one of %2)</source>
        <translation>&apos;%1&apos; ist kein unsicherer Parameter dieses Prüfstands (einer von %2)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is declared twice</source>
        <translation>&apos;%1&apos; ist doppelt angegeben</translation>
    </message>
    <message>
        <source>needs min and max</source>
        <translation>braucht min und max</translation>
    </message>
    <message>
        <source>min %1 and max %2: need 0 &lt; min &lt;= max</source>
        <translation>min %1 und max %2: nötig ist 0 &lt; min &lt;= max</translation>
    </message>
    <message>
        <source>%1 is outside [min, max] = [%2, %3]</source>
        <translation>%1 liegt außerhalb von [min, max] = [%2, %3]</translation>
    </message>
    <message>
        <source>%1 differs from parameters.%2 = %3</source>
        <translation>%1 weicht von parameters.%2 = %3 ab</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not one of knob, steps, square, setpoints, sweep, multisine, pulses</source>
        <translation>&apos;%1&apos; ist keines von knob, steps, square, setpoints, sweep, multisine, pulses</translation>
    </message>
    <message>
        <source>an excitation (%1) needs fromHz, toHz, durationS and amplitude</source>
        <translation>eine Anregung (%1) braucht fromHz, toHz, durationS und amplitude</translation>
    </message>
    <message>
        <source>missing: an experiment needs a reference program (knob, steps, square, setpoints, sweep, multisine or pulses)</source>
        <translation>fehlt: ein Experiment braucht ein Sollwertprogramm (knob, steps, square, setpoints, sweep, multisine oder pulses)</translation>
    </message>
    <message>
        <source>must be &quot;model&quot;, &quot;paper&quot; or a list of {&quot;naturalFrequency&quot;, &quot;damping&quot;}</source>
        <translation>muss &quot;model&quot;, &quot;paper&quot; oder eine Liste von {&quot;naturalFrequency&quot;, &quot;damping&quot;} sein</translation>
    </message>
    <message>
        <source>is empty: name the rig file or built-in rig (arm, pendulum) the experiment is written for, or leave the key out</source>
        <translation>ist leer: die Prüfstandsdatei oder den eingebauten Prüfstand (arm, pendulum) nennen, für den das Experiment geschrieben ist, oder den Schlüssel weglassen</translation>
    </message>
    <message>
        <source>must be a whole number (got %1)</source>
        <translation>muss eine ganze Zahl sein (erhalten: %1)</translation>
    </message>
</context>
<context>
    <name>posicast::io</name>
    <message>
        <source>expected an expression (text) or a number</source>
        <translation>Ausdruck (Text) oder Zahl erwartet</translation>
    </message>
    <message>
        <source>needs numerator and denominator expressions or a list of cases</source>
        <translation>braucht Zähler- und Nennerausdrücke oder eine Liste von Fällen</translation>
    </message>
    <message>
        <source>uncertain parameters need numerator and denominator expressions</source>
        <translation>unsichere Parameter brauchen Zähler- und Nennerausdrücke</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>&apos;%1&apos; kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>frequency, magnitudeDb and phaseDeg need the same length</source>
        <translation>frequency, magnitudeDb und phaseDeg müssen gleich lang sein</translation>
    </message>
    <message>
        <source>unknown spec kind &apos;%1&apos; (robustStability, outputDisturbance, inputDisturbance, tracking, controlEffort, inputDisturbanceEffort, sensorNoise, weightedSensitivity)</source>
        <translation>unbekannte Spezifikationsart &apos;%1&apos; (robustStability, outputDisturbance, inputDisturbance, tracking, controlEffort, inputDisturbanceEffort, sensorNoise, weightedSensitivity)</translation>
    </message>
    <message>
        <source>unknown unit &apos;%1&apos; (dB or linear)</source>
        <translation>unbekannte Einheit &apos;%1&apos; (dB oder linear)</translation>
    </message>
    <message>
        <source>unknown element &apos;%1&apos; (gain, integrator, realPole, realZero, complexPole, complexZero, leadLag, notch)</source>
        <translation>unbekanntes Element &apos;%1&apos; (gain, integrator, realPole, realZero, complexPole, complexZero, leadLag, notch)</translation>
    </message>
    <message>
        <source>expected &quot;posicast-qft-design&quot;, got &quot;%1&quot;</source>
        <translation>&quot;posicast-qft-design&quot; erwartet, erhalten: &quot;%1&quot;</translation>
    </message>
    <message>
        <source>only version 1 is known</source>
        <translation>nur Version 1 ist bekannt</translation>
    </message>
    <message>
        <source>unknown built-in design &apos;%1&apos; (known: %2)</source>
        <translation>unbekannter eingebauter Entwurf &apos;%1&apos; (bekannt: %2)</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>&apos;%1&apos; kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true oder false</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <source>text</source>
        <translation>Text</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>ein Array</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>not valid JSON at byte %1: %2</source>
        <translation>kein gültiges JSON bei Byte %1: %2</translation>
    </message>
    <message>
        <source>the file must hold one JSON object</source>
        <translation>die Datei muss genau ein JSON-Objekt enthalten</translation>
    </message>
    <message>
        <source>unknown key (known here: %1)</source>
        <translation>unbekannter Schlüssel (hier bekannt: %1)</translation>
    </message>
    <message>
        <source>missing</source>
        <translation>fehlt</translation>
    </message>
    <message>
        <source>must be a number, not %1</source>
        <translation>muss eine Zahl sein, nicht %1</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>muss eine endliche Zahl sein</translation>
    </message>
    <message>
        <source>must be a whole number (got %1)</source>
        <translation>muss eine ganze Zahl sein (erhalten: %1)</translation>
    </message>
    <message>
        <source>must be true or false, not %1</source>
        <translation>muss true oder false sein, nicht %1</translation>
    </message>
    <message>
        <source>must be text, not %1</source>
        <translation>muss Text sein, nicht %1</translation>
    </message>
    <message>
        <source>must be an object { ... }, not %1</source>
        <translation>muss ein Objekt { ... } sein, nicht %1</translation>
    </message>
    <message>
        <source>must be an array [ ... ], not %1</source>
        <translation>muss ein Array [ ... ] sein, nicht %1</translation>
    </message>
    <message>
        <source>%1: cannot be read: %2</source>
        <translation>%1: kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>unknown excitation &apos;%1&apos; (sweep, multisine or pulses)</source>
        <translation>unbekannte Anregung &apos;%1&apos; (sweep, multisine oder pulses)</translation>
    </message>
    <message>
        <source>%1: larger than %2 MB, more than a rig, experiment or design file holds</source>
        <translation>%1: größer als %2 MB, mehr als eine Prüfstands-, Experiment- oder Entwurfsdatei enthält</translation>
    </message>
</context>
<context>
    <name>posicast::rig::SerialLink</name>
    <message>
        <source>the rig reported fault %1: %2</source>
        <translation>der Prüfstand meldete Fehler %1: %2</translation>
    </message>
    <message>
        <source>the rig on %1 came back as a different rig (%2)</source>
        <translation>der Prüfstand an %1 kam als ein anderer Prüfstand zurück (%2)</translation>
    </message>
    <message>
        <source>the rig on %1 restarted during the run (HELLO while running)</source>
        <translation>der Prüfstand an %1 hat während des Laufs neu gestartet (HELLO im Lauf)</translation>
    </message>
</context>
<context>
    <name>posicast::rig::SerialRig</name>
    <message>
        <source>cannot create the serial rig&apos;s command pipe</source>
        <translation>die Befehlsleitung (Pipe) des seriellen Prüfstands kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>cannot open serial port %1: %2</source>
        <translation>serielle Schnittstelle %1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>no rig answered on %1 within %2 s (no HELLO)</source>
        <translation>an %1 hat innerhalb von %2 s kein Prüfstand geantwortet (kein HELLO)</translation>
    </message>
    <message>
        <source>the rig on %1 has no acceleration channel, which Posicast needs</source>
        <translation>der Prüfstand an %1 hat keinen Beschleunigungskanal, den Posicast braucht</translation>
    </message>
    <message>
        <source>%1 on the serial line %2</source>
        <translation>%1 an der seriellen Leitung %2</translation>
    </message>
    <message>
        <source>the rig on %1 does not answer</source>
        <translation>der Prüfstand an %1 antwortet nicht</translation>
    </message>
    <message>
        <source>stopped: %1</source>
        <translation>angehalten: %1</translation>
    </message>
    <message>
        <source>connecting to %1 was cancelled</source>
        <translation>das Verbinden mit %1 wurde abgebrochen</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <source>the serial line %1 was silent for %2 s (timeout %3 s)</source>
        <translation>die serielle Leitung %1 war %2 s lang stumm (Zeitgrenze %3 s)</translation>
    </message>
    <message>
        <source>no telemetry from the rig on %1 for %2 s (timeout %3 s) although commands were sent</source>
        <translation>keine Telemetrie vom Prüfstand an %1 seit %2 s (Zeitgrenze %3 s), obwohl Befehle gesendet wurden</translation>
    </message>
    <message>
        <source>the serial line %1 closed</source>
        <translation>die serielle Leitung %1 wurde geschlossen</translation>
    </message>
    <message>
        <source>the rig acknowledged STOP</source>
        <translation>der Prüfstand hat STOP bestätigt</translation>
    </message>
    <message>
        <source>the rig&apos;s watchdog makes it safe within %1 ms</source>
        <translation>der Watchdog des Prüfstands macht ihn binnen %1 ms sicher</translation>
    </message>
    <message>
        <source>no acknowledgement in %1 ms: the rig&apos;s watchdog makes it safe within %2 ms</source>
        <translation>keine Bestätigung binnen %1 ms: der Watchdog des Prüfstands macht ihn binnen %2 ms sicher</translation>
    </message>
</context>
<context>
    <name>posicast::rigd</name>
    <message>
        <source>%1: &apos;%2&apos; is not a probability between 0 and 1</source>
        <translation>%1: &apos;%2&apos; ist keine Wahrscheinlichkeit zwischen 0 und 1</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a time in seconds &gt;= 0</source>
        <translation>%1: &apos;%2&apos; ist keine Zeit in Sekunden &gt;= 0</translation>
    </message>
    <message>
        <source>Serves a simulated rig over a pseudo-terminal (docs/protocol.md).</source>
        <translation>Stellt einen simulierten Prüfstand über ein Pseudo-Terminal bereit (docs/protocol.md).</translation>
    </message>
    <message>
        <source>arm, pendulum or a rig file.</source>
        <translation>arm, pendulum oder eine Prüfstandsdatei.</translation>
    </message>
    <message>
        <source>RIG</source>
        <translation>PRÜFSTAND</translation>
    </message>
    <message>
        <source>Also make PATH a symbolic link to the device.</source>
        <translation>Zusätzlich PFAD als symbolischen Link auf das Gerät anlegen.</translation>
    </message>
    <message>
        <source>PATH</source>
        <translation>PFAD</translation>
    </message>
    <message>
        <source>Random seed of the rig&apos;s noise and of the fault injection.</source>
        <translation>Startwert des Rauschens des Prüfstands und der Fehlereinspeisung.</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Send a burst of random bytes before a frame with this probability.</source>
        <translation>Mit dieser Wahrscheinlichkeit vor einem Frame eine Folge zufälliger Bytes senden.</translation>
    </message>
    <message>
        <source>P</source>
        <translation>P</translation>
    </message>
    <message>
        <source>Drop a telemetry frame with this probability.</source>
        <translation>Einen Telemetrie-Frame mit dieser Wahrscheinlichkeit verwerfen.</translation>
    </message>
    <message>
        <source>Go silent at this rig time [s].</source>
        <translation>Zu dieser Prüfstandszeit verstummen [s].</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>Stay silent this long [s].</source>
        <translation>So lange stumm bleiben [s].</translation>
    </message>
    <message>
        <source>Silence timeout the rig declares and applies itself [s] (default 0.3).</source>
        <translation>Stille-Zeitgrenze, die der Prüfstand meldet und selbst anwendet [s] (Standard 0,3).</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos;</source>
        <translation>unerwartetes Argument &apos;%1&apos;</translation>
    </message>
    <message>
        <source>--rig is required (arm, pendulum or a rig file)</source>
        <translation>--rig ist erforderlich (arm, pendulum oder eine Prüfstandsdatei)</translation>
    </message>
    <message>
        <source>--pause-at and --pause-for go together</source>
        <translation>--pause-at und --pause-for gehören zusammen</translation>
    </message>
    <message>
        <source>--timeout: %1 s is outside 0.3 to 60 s</source>
        <translation>--timeout: %1 s liegt außerhalb von 0,3 bis 60 s</translation>
    </message>
    <message>
        <source>--seed: &apos;%1&apos; is not a whole number &gt;= 0</source>
        <translation>--seed: &apos;%1&apos; ist keine ganze Zahl &gt;= 0</translation>
    </message>
    <message>
        <source>posicast-rigd: cannot create a pseudo-terminal: %1</source>
        <translation>posicast-rigd: kein Pseudo-Terminal verfügbar: %1</translation>
    </message>
    <message>
        <source>posicast-rigd: cannot make the link %1</source>
        <translation>posicast-rigd: der Link %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source> (link %1)</source>
        <translation> (Link %1)</translation>
    </message>
    <message>
        <source>Keep the simulation&apos;s state when a new host session starts (default: reset it).</source>
        <translation>Den Zustand der Simulation behalten, wenn eine neue Host-Sitzung beginnt (Vorgabe: zurücksetzen).</translation>
    </message>
    <message>
        <source>Scheduling of rigd&apos;s loop: fifo (SCHED_FIFO when permitted) or other (default fifo).</source>
        <translation>Scheduling der Schleife von rigd: fifo (SCHED_FIFO, wenn erlaubt) oder other (Vorgabe fifo).</translation>
    </message>
    <message>
        <source>POLICY</source>
        <translation>STRATEGIE</translation>
    </message>
    <message>
        <source>SCHED_FIFO priority of rigd&apos;s loop, 1 to 99 (default 80).</source>
        <translation>SCHED_FIFO-Priorität der Schleife von rigd, 1 bis 99 (Vorgabe 80).</translation>
    </message>
    <message>
        <source>--policy: &apos;%1&apos; is not fifo or other</source>
        <translation>--policy: &apos;%1&apos; ist weder fifo noch other</translation>
    </message>
    <message>
        <source>--priority: &apos;%1&apos; is not a whole number from 1 to 99</source>
        <translation>--priority: &apos;%1&apos; ist keine ganze Zahl von 1 bis 99</translation>
    </message>
    <message>
        <source>--link: %1 exists and is not a posicast-rigd link (a symbolic link to /dev/pts/N); choose another path or remove it yourself</source>
        <translation>--link: %1 existiert und ist kein posicast-rigd-Link (ein symbolischer Link auf /dev/pts/N); einen anderen Pfad wählen oder die Datei selbst entfernen</translation>
    </message>
    <message>
        <source>posicast-rigd: loop scheduling %1</source>
        <translation>posicast-rigd: Scheduling der Schleife %1</translation>
    </message>
    <message>
        <source>Send each TELEMETRY this many COMMANDs late, 0 to %1 (a delayed measurement; default 0).</source>
        <translation>Jede TELEMETRY so viele COMMANDs später senden, 0 bis %1 (eine verzögerte Messung; Standard 0).</translation>
    </message>
    <message>
        <source>K</source>
        <translation>K</translation>
    </message>
    <message>
        <source>--delay-ticks: &apos;%1&apos; is not a whole number from 0 to %2</source>
        <translation>--delay-ticks: &apos;%1&apos; ist keine ganze Zahl von 0 bis %2</translation>
    </message>
    <message>
        <source>Who clocks the ticks: stepped (one per COMMAND, the host&apos;s clock) or rig (rigd&apos;s own timer, as a microcontroller&apos;s; default stepped).</source>
        <translation>Wer die Takte vorgibt: stepped (einer je COMMAND, der Takt des Hosts) oder rig (rigds eigener Zeitgeber, wie der eines Mikrocontrollers; Vorgabe stepped).</translation>
    </message>
    <message>
        <source>CLOCK</source>
        <translation>TAKT</translation>
    </message>
    <message>
        <source>--clock: &apos;%1&apos; is not stepped or rig</source>
        <translation>--clock: &apos;%1&apos; ist weder stepped noch rig</translation>
    </message>
    <message>
        <source>posicast-rigd: %1 at %2 Hz, %3, on %4</source>
        <translation>posicast-rigd: %1 mit %2 Hz, %3, an %4</translation>
    </message>
    <message>
        <source>rig-clocked</source>
        <translation>vom Prüfstand getaktet</translation>
    </message>
    <message>
        <source>stepped</source>
        <translation>schrittweise</translation>
    </message>
</context>
<context>
    <name>posicast::rigd::Server</name>
    <message>
        <source>host gone (no valid frame for %1 s)</source>
        <translation>Host weg (seit %1 s kein gültiger Frame)</translation>
    </message>
    <message>
        <source>fault BAD_COMMAND</source>
        <translation>Fehler BAD_COMMAND</translation>
    </message>
    <message>
        <source>STOP received (%1 stale COMMANDs dropped in this session)</source>
        <translation>STOP empfangen (%1 veraltete COMMANDs in dieser Sitzung verworfen)</translation>
    </message>
    <message>
        <source>STOP received</source>
        <translation>STOP empfangen</translation>
    </message>
    <message>
        <source>host connected</source>
        <translation>Host verbunden</translation>
    </message>
    <message>
        <source>new host session: simulation reset (seed %1)</source>
        <translation>neue Host-Sitzung: Simulation zurückgesetzt (Startwert %1)</translation>
    </message>
    <message>
        <source>new host session: simulation state kept (--keep-state)</source>
        <translation>neue Host-Sitzung: Zustand der Simulation behalten (--keep-state)</translation>
    </message>
    <message>
        <source>safe value applied (%1 = %2 %3)</source>
        <translation>sicherer Wert angelegt (%1 = %2 %3)</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>the wait for the line took %1 s (at most %2 s asked): the pseudo-terminal&apos;s kernel worker (or rigd itself) did not get the CPU</source>
        <translation>das Warten auf die Leitung dauerte %1 s (höchstens %2 s verlangt): der Kernel-Worker des Pseudo-Terminals (oder rigd selbst) bekam keine CPU</translation>
    </message>
    <message>
        <source>fault HOST_SILENT: no COMMAND for %1 s while rigd watched the line</source>
        <translation>Fehler HOST_SILENT: seit %1 s kein COMMAND, während rigd die Leitung beobachtete</translation>
    </message>
</context>
<context>
    <name>posicast::storage</name>
    <message>
        <source>Recording stopped: %1. The session keeps the %2 frames written before the error.</source>
        <translation>Aufzeichnung angehalten: %1. Die Sitzung behält die %2 vor dem Fehler geschriebenen Frames.</translation>
    </message>
</context>
<context>
    <name>posicast::storage::LabPublisher</name>
    <message>
        <source>Publishing %1 sessions to %2</source>
        <translation>%1 Sitzungen werden auf %2 veröffentlicht</translation>
    </message>
    <message>
        <source>Every session is published to %1</source>
        <translation>Jede Sitzung ist auf %1 veröffentlicht</translation>
    </message>
    <message>
        <source>Lab server unreachable, publishing again in %1 s: %2</source>
        <translation>Laborserver nicht erreichbar, neuer Versuch in %1 s: %2</translation>
    </message>
    <message>
        <source>Publishing stopped: %1</source>
        <translation>Veröffentlichen angehalten: %1</translation>
    </message>
    <message>
        <source>Session %1 was not published (the others were): %2</source>
        <translation>Sitzung %1 wurde nicht veröffentlicht (die anderen schon): %2</translation>
    </message>
</context>
<context>
    <name>posicast::ui::AboutDialog</name>
    <message>
        <source>About Posicast</source>
        <translation>Über Posicast</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Posicast %1&lt;/h2&gt;&lt;p&gt;A workbench for tuning and monitoring vibration control on lab rigs: input shapers that tune themselves online, QFT loop design on a Nichols chart, live plots and recorded sessions.&lt;/p&gt;&lt;p&gt;Running on Qt %2 (built with Qt %3).&lt;/p&gt;&lt;h3&gt;Built from&lt;/h3&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt %2&lt;/td&gt;&lt;td&gt;LGPL 3.0&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen %4&lt;/td&gt;&lt;td&gt;MPL 2.0&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;SQLite %5&lt;/td&gt;&lt;td&gt;public domain&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;muparser&lt;/td&gt;&lt;td&gt;BSD 2-clause&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Google Benchmark (benchmarks only)&lt;/td&gt;&lt;td&gt;Apache 2.0&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;h2&gt;Posicast %1&lt;/h2&gt;&lt;p&gt;Eine Werkbank zum Einstellen und Überwachen der Schwingungsregelung an Laborprüfständen: Eingangsformer, die sich im Betrieb selbst einstellen, QFT-Reglerentwurf im Nichols-Diagramm, Live-Plots und aufgezeichnete Sitzungen.&lt;/p&gt;&lt;p&gt;Läuft auf Qt %2 (gebaut mit Qt %3).&lt;/p&gt;&lt;h3&gt;Gebaut aus&lt;/h3&gt;&lt;table&gt;&lt;tr&gt;&lt;td&gt;Qt %2&lt;/td&gt;&lt;td&gt;LGPL 3.0&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Eigen %4&lt;/td&gt;&lt;td&gt;MPL 2.0&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;SQLite %5&lt;/td&gt;&lt;td&gt;gemeinfrei (public domain)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;muparser&lt;/td&gt;&lt;td&gt;BSD 2-clause&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Google Benchmark (nur Benchmarks)&lt;/td&gt;&lt;td&gt;Apache 2.0&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
</context>
<context>
    <name>posicast::ui::CalibrateWindow</name>
    <message>
        <source>Calibrate the rig</source>
        <translation>Prüfstand kalibrieren</translation>
    </message>
    <message>
        <source>Logarithmic sine sweep</source>
        <translation>Logarithmischer Sinus-Sweep</translation>
    </message>
    <message>
        <source>Multisine (Schroeder phases)</source>
        <translation>Multisinus (Schroeder-Phasen)</translation>
    </message>
    <message>
        <source>Pulse train</source>
        <translation>Pulsfolge</translation>
    </message>
    <message>
        <source>Sweep: equal time per octave, the most energy per band. Multisine: periodic, low crest factor. Pulses: free decays between alternating pulses.</source>
        <translation>Sweep: gleiche Zeit je Oktave, die meiste Energie je Band. Multisinus: periodisch, kleiner Scheitelfaktor. Pulse: freie Ausschwingvorgänge zwischen Pulsen wechselnden Vorzeichens.</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>The largest deviation of the reference from where the rig stands</source>
        <translation>Die größte Abweichung der Führungsgröße von der Lage, in der der Prüfstand steht</translation>
    </message>
    <message>
        <source>The most mode pairs the fit tries; the information criterion picks the order</source>
        <translation>Die meisten Modenpaare, die die Anpassung versucht; das Informationskriterium wählt die Ordnung</translation>
    </message>
    <message>
        <source>Record the run as a session</source>
        <translation>Lauf als Sitzung aufzeichnen</translation>
    </message>
    <message>
        <source>Keep the excitation in the session library, to re-analyse it with posicast-cli identify --session</source>
        <translation>Die Anregung in der Sitzungsbibliothek behalten, um sie mit posicast-cli identify --session erneut auszuwerten</translation>
    </message>
    <message>
        <source>&amp;Excitation:</source>
        <translation>&amp;Anregung:</translation>
    </message>
    <message>
        <source>&amp;From:</source>
        <translation>&amp;Von:</translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation>&amp;Bis:</translation>
    </message>
    <message>
        <source>&amp;Duration:</source>
        <translation>&amp;Dauer:</translation>
    </message>
    <message>
        <source>&amp;Amplitude:</source>
        <translation>Am&amp;plitude:</translation>
    </message>
    <message>
        <source>Most &amp;modes:</source>
        <translation>Höchstens &amp;Moden:</translation>
    </message>
    <message>
        <source>Excitation (shaper off)</source>
        <translation>Anregung (Former aus)</translation>
    </message>
    <message>
        <source>&amp;Run calibration</source>
        <translation>Kalibrierung &amp;starten</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>Abbre&amp;chen</translation>
    </message>
    <message>
        <source>Stop the excitation (the rig is tripped to its safe state, as by Stop)</source>
        <translation>Die Anregung beenden (der Prüfstand geht in seinen sicheren Zustand, wie bei Stopp)</translation>
    </message>
    <message>
        <source>f [Hz]</source>
        <translation>f [Hz]</translation>
    </message>
    <message>
        <source>ωn [rad/s]</source>
        <translation>ωn [rad/s]</translation>
    </message>
    <message>
        <source>ζ [-]</source>
        <translation>ζ [-]</translation>
    </message>
    <message>
        <source>half-power ζ [-]</source>
        <translation>Halbwertsbreiten-ζ [-]</translation>
    </message>
    <message>
        <source>model ωn [rad/s]</source>
        <translation>Modell ωn [rad/s]</translation>
    </message>
    <message>
        <source>error ωn</source>
        <translation>Fehler ωn</translation>
    </message>
    <message>
        <source>model ζ [-]</source>
        <translation>Modell ζ [-]</translation>
    </message>
    <message>
        <source>error ζ</source>
        <translation>Fehler ζ</translation>
    </message>
    <message>
        <source>Identified modes, ± one standard deviation; the model&apos;s closed-loop modes beside them on a simulated rig</source>
        <translation>Identifizierte Moden, ± eine Standardabweichung; bei einem simulierten Prüfstand daneben die Moden des geschlossenen Kreises aus dem Modell</translation>
    </message>
    <message>
        <source>shaper</source>
        <translation>Former</translation>
    </message>
    <message>
        <source>designed for [Hz]</source>
        <translation>ausgelegt für [Hz]</translation>
    </message>
    <message>
        <source>predicted vibration [%]</source>
        <translation>vorhergesagte Schwingung [%]</translation>
    </message>
    <message>
        <source>duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
    <message>
        <source>smoothing [s]</source>
        <translation>Glättung [s]</translation>
    </message>
    <message>
        <source>why</source>
        <translation>Begründung</translation>
    </message>
    <message>
        <source>Every shaper of the registry on the dominant mode and on all identified modes, best first: the vibration it is predicted to leave in the measured response (worst over 0.5–1.5 times the identified damping)</source>
        <translation>Jeder Former des Verzeichnisses auf der dominanten Mode und auf allen identifizierten Moden, der beste zuerst: die Schwingung, die er in der gemessenen Antwort voraussichtlich übrig lässt (die schlechteste über das 0,5- bis 1,5-Fache der identifizierten Dämpfung)</translation>
    </message>
    <message>
        <source>&amp;Use recommended shaper</source>
        <translation>Empfohlenen Former &amp;verwenden</translation>
    </message>
    <message>
        <source>Put the chosen shaper and its modes into the Shaping dock and design it (adaptive tuning off: the measured modes replace the estimate)</source>
        <translation>Den gewählten Former und seine Moden in die Formung übernehmen und auslegen (adaptive Abstimmung aus: die gemessenen Moden ersetzen die Schätzung)</translation>
    </message>
    <message>
        <source>Export &amp;JSON...</source>
        <translation>&amp;JSON exportieren...</translation>
    </message>
    <message>
        <source>Save &amp;graph...</source>
        <translation>&amp;Grafik speichern...</translation>
    </message>
    <message>
        <source>Identified modes</source>
        <translation>Identifizierte Moden</translation>
    </message>
    <message>
        <source>Shapers, best first</source>
        <translation>Former, der beste zuerst</translation>
    </message>
    <message>
        <source>Emergency stop: the calibration was abandoned. The rig holds its safe state until Stop (Shift+F5).</source>
        <translation>Not-Halt: Die Kalibrierung wurde abgebrochen. Der Prüfstand hält seinen sicheren Zustand bis Stopp (Umschalt+F5).</translation>
    </message>
    <message>
        <source>The rig stopped the run (%1): the calibration was abandoned.</source>
        <translation>Der Prüfstand hat den Lauf beendet (%1): Die Kalibrierung wurde abgebrochen.</translation>
    </message>
    <message>
        <source>The run ended before the excitation did: the calibration was abandoned.</source>
        <translation>Der Lauf endete vor der Anregung: Die Kalibrierung wurde abgebrochen.</translation>
    </message>
    <message>
        <source>Choose the excitation and press Run calibration. It runs on the connected rig with the shaper off; F12 stops it at once.</source>
        <translation>Anregung wählen und „Kalibrierung starten“ drücken. Sie läuft auf dem verbundenen Prüfstand mit ausgeschaltetem Former; F12 hält sie sofort an.</translation>
    </message>
    <message>
        <source>&lt;b&gt;No rig connected.&lt;/b&gt; Connect one (Rig ▸ Connect, Ctrl+K), then calibrate it.</source>
        <translation>&lt;b&gt;Kein Prüfstand verbunden.&lt;/b&gt; Einen verbinden (Prüfstand ▸ Verbinden, Strg+K), dann kalibrieren.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Rig:&lt;/b&gt; %1, %2 Hz%3</source>
        <translation>&lt;b&gt;Prüfstand:&lt;/b&gt; %1, %2 Hz%3</translation>
    </message>
    <message>
        <source> (serial)</source>
        <translation> (seriell)</translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation> (simuliert)</translation>
    </message>
    <message>
        <source>Connect a rig first (Rig ▸ Connect, Ctrl+K).</source>
        <translation>Zuerst einen Prüfstand verbinden (Prüfstand ▸ Verbinden, Strg+K).</translation>
    </message>
    <message>
        <source>Stop the run first (Shift+F5): the calibration runs the rig itself, with the shaper off.</source>
        <translation>Zuerst den Lauf stoppen (Umschalt+F5): Die Kalibrierung betreibt den Prüfstand selbst, mit ausgeschaltetem Former.</translation>
    </message>
    <message>
        <source>Cannot run this excitation: %1</source>
        <translation>Diese Anregung kann nicht laufen: %1</translation>
    </message>
    <message>
        <source>Exciting the rig: %1 s of %2 to %3 Hz ...</source>
        <translation>Der Prüfstand wird angeregt: %1 s von %2 bis %3 Hz ...</translation>
    </message>
    <message>
        <source>The calibration did not start (see the main window&apos;s message).</source>
        <translation>Die Kalibrierung ist nicht gestartet (siehe die Meldung im Hauptfenster).</translation>
    </message>
    <message>
        <source>This rig&apos;s frames carry no reference or no acceleration: it cannot be calibrated.</source>
        <translation>Die Datensätze dieses Prüfstands enthalten keine Führungsgröße oder keine Beschleunigung: Er kann nicht kalibriert werden.</translation>
    </message>
    <message>
        <source>The rig went to its safe state: the calibration was abandoned.</source>
        <translation>Der Prüfstand ging in seinen sicheren Zustand: Die Kalibrierung wurde abgebrochen.</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s) of the excitation were lost (the display could not keep up); an identification needs every sample. Run it again.</source>
        <translation>
            <numerusform>%n Abtastwert der Anregung ging verloren (die Anzeige kam nicht mit); eine Identifikation braucht jeden Abtastwert. Bitte erneut starten.</numerusform>
            <numerusform>%n Abtastwerte der Anregung gingen verloren (die Anzeige kam nicht mit); eine Identifikation braucht jeden Abtastwert. Bitte erneut starten.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 s of %2 s</source>
        <translation>%1 s von %2 s</translation>
    </message>
    <message>
        <source>Cancelled: the excitation was stopped and the rig tripped to its safe state; nothing was identified.</source>
        <translation>Abgebrochen: Die Anregung wurde beendet und der Prüfstand in seinen sicheren Zustand versetzt; nichts wurde identifiziert.</translation>
    </message>
    <message>
        <source>Cancelled: the identification was dropped.</source>
        <translation>Abgebrochen: Die Identifikation wurde verworfen.</translation>
    </message>
    <message>
        <source>Identifying: Welch spectra, modal fit, shaper ranking ...</source>
        <translation>Identifikation: Welch-Spektren, Modalanpassung, Rangfolge der Former ...</translation>
    </message>
    <message>
        <source>Cannot identify: %1</source>
        <translation>Identifikation nicht möglich: %1</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>%1/%2</source>
        <translation>%1/%2</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>mode %1</source>
        <translation>Mode %1</translation>
    </message>
    <message>
        <source>leaves more than %1 %</source>
        <translation>lässt mehr als %1 % übrig</translation>
    </message>
    <message>
        <source>recommended: the shortest within %1 %</source>
        <translation>empfohlen: der kürzeste innerhalb %1 %</translation>
    </message>
    <message>
        <source>within %1 %, but longer</source>
        <translation>innerhalb %1 %, aber länger</translation>
    </message>
    <message>
        <source>Welch: %1 segments of %2 s (resolution %3 Hz); fit: %4 pole pairs on %5 points, normalised error %6.</source>
        <translation>Welch: %1 Abschnitte zu %2 s (Auflösung %3 Hz); Anpassung: %4 Polpaare auf %5 Punkten, normierter Fehler %6.</translation>
    </message>
    <message>
        <source>No mode was identified in the band: try a longer excitation, a larger amplitude or another band.</source>
        <translation>Im Band wurde keine Mode identifiziert: eine längere Anregung, eine größere Amplitude oder ein anderes Band versuchen.</translation>
    </message>
    <message numerus="yes">
        <source>Identified %n mode(s). Recommended: %1.</source>
        <translation>
            <numerusform>%n Mode identifiziert. Empfohlen: %1.</numerusform>
            <numerusform>%n Moden identifiziert. Empfohlen: %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>none</source>
        <translation>keiner</translation>
    </message>
    <message>
        <source>&amp;Use selected shaper</source>
        <translation>Gewählten Former &amp;verwenden</translation>
    </message>
    <message>
        <source>Not exported: %1</source>
        <translation>Nicht exportiert: %1</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>Exportiert nach %1</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Graph saved to %1</source>
        <translation>Grafik gespeichert unter %1</translation>
    </message>
    <message>
        <source>Export the calibration</source>
        <translation>Kalibrierung exportieren</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Save the graph</source>
        <translation>Grafik speichern</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <source>The rig is not connected: the calibration was abandoned.</source>
        <translation>Der Prüfstand ist nicht verbunden: Die Kalibrierung wurde abgebrochen.</translation>
    </message>
    <message>
        <source>session </source>
        <translation>Sitzung </translation>
    </message>
    <message>
        <source>&amp;Identify</source>
        <translation>&amp;Identifizieren</translation>
    </message>
    <message>
        <source>session %1</source>
        <translation>Sitzung %1</translation>
    </message>
    <message>
        <source>no calibration recorded yet</source>
        <translation>noch keine Kalibrierung aufgezeichnet</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>Ö&amp;ffnen</translation>
    </message>
    <message>
        <source>Identify the chosen calibration again, over the band and the samples of its own excitation</source>
        <translation>Die gewählte Kalibrierung erneut identifizieren, über das Band und die Abtastwerte ihrer eigenen Anregung</translation>
    </message>
    <message>
        <source>Identify any recorded run of the session library (r_shaped to acc): a calibration over its own band, another run over the band above</source>
        <translation>Einen beliebigen aufgezeichneten Lauf der Sitzungsbibliothek identifizieren (r_shaped nach acc): eine Kalibrierung über ihr eigenes Band, einen anderen Lauf über das Band oben</translation>
    </message>
    <message>
        <source>Any recorded run:</source>
        <translation>Beliebiger aufgezeichneter Lauf:</translation>
    </message>
    <message>
        <source>Recorded calibrations</source>
        <translation>Aufgezeichnete Kalibrierungen</translation>
    </message>
    <message>
        <source>Frequency response |H|</source>
        <translation>Frequenzgang |H|</translation>
    </message>
    <message>
        <source>Acceleration PSD</source>
        <translation>Leistungsdichte der Beschleunigung</translation>
    </message>
    <message>
        <source>The graph&apos;s first panel: the measured response with what each shaper leaves of it, |H| V; or the acceleration&apos;s power spectral density with S V²</source>
        <translation>Das erste Feld der Grafik: der gemessene Frequenzgang mit dem, was jeder Former davon übrig lässt, |H| V; oder die spektrale Leistungsdichte der Beschleunigung mit S V²</translation>
    </message>
    <message>
        <source>Every &amp;shaper</source>
        <translation>A&amp;lle Former</translation>
    </message>
    <message>
        <source>Draw what every ranked shaper leaves, or only the selected one</source>
        <translation>Zeichnen, was jeder bewertete Former übrig lässt, oder nur der gewählte</translation>
    </message>
    <message>
        <source>The calibrations of the session library, newest first (recorded here with &quot;Record the run&quot; or by posicast-cli calibrate --record)</source>
        <translation>Die Kalibrierungen der Sitzungsbibliothek, die neueste zuerst (hier mit „Lauf als Sitzung aufzeichnen“ oder mit posicast-cli calibrate --record aufgezeichnet)</translation>
    </message>
    <message>
        <source>Cannot read the session library: %1</source>
        <translation>Die Sitzungsbibliothek kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Session %1, a calibration: identified over its own excitation (%2 to %3 Hz, %4 s).</source>
        <translation>Sitzung %1, eine Kalibrierung: über ihre eigene Anregung identifiziert (%2 bis %3 Hz, %4 s).</translation>
    </message>
    <message>
        <source>Session %1 is a calibration recorded without its excitation (by an older version): identified over the band set here.</source>
        <translation>Sitzung %1 ist eine Kalibrierung, die ohne ihre Anregung aufgezeichnet wurde (von einer älteren Version): über das hier eingestellte Band identifiziert.</translation>
    </message>
    <message>
        <source>Session %1 is not a calibration: identified over the band set here.</source>
        <translation>Sitzung %1 ist keine Kalibrierung: über das hier eingestellte Band identifiziert.</translation>
    </message>
    <message numerus="yes">
        <source>%1 on %n modes: %2 %, %3 s</source>
        <translation>
            <numerusform>%1 auf %n Mode: %2 %, %3 s</numerusform>
            <numerusform>%1 auf %n Moden: %2 %, %3 s</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 at %2 Hz: %3 %, %4 s</source>
        <translation>%1 bei %2 Hz: %3 %, %4 s</translation>
    </message>
</context>
<context>
    <name>posicast::ui::CompareWindow</name>
    <message>
        <source>Compare sessions %1 and %2</source>
        <translation>Sitzungen %1 und %2 vergleichen</translation>
    </message>
    <message>
        <source>Cannot compare sessions %1 and %2: %3</source>
        <translation>Sitzungen %1 und %2 können nicht verglichen werden: %3</translation>
    </message>
    <message>
        <source>Position, aligned at the first step</source>
        <translation>Position, am ersten Sprung ausgerichtet</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Beschleunigung</translation>
    </message>
    <message>
        <source>reference (A)</source>
        <translation>Sollwert (A)</translation>
    </message>
    <message>
        <source>B / A</source>
        <translation>B / A</translation>
    </message>
    <message>
        <source>Overshoot [%]</source>
        <translation>Überschwingen [%]</translation>
    </message>
    <message>
        <source>Residual acceleration, peak [%1]</source>
        <translation>Restbeschleunigung, Spitze [%1]</translation>
    </message>
    <message>
        <source>RMS acceleration [%1]</source>
        <translation>Effektivwert der Beschleunigung [%1]</translation>
    </message>
    <message>
        <source>not settled</source>
        <translation>nicht eingeschwungen</translation>
    </message>
    <message>
        <source>Settling time (%1 % band) [s]</source>
        <translation>Einschwingzeit (%1-%-Band) [s]</translation>
    </message>
    <message>
        <source>Residual RMS after %1 s [%2]</source>
        <translation>Rest-Effektivwert nach %1 s [%2]</translation>
    </message>
    <message>
        <source>%1: %2 (#%3, %4)</source>
        <translation>%1: %2 (#%3, %4)</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:%1&apos;&gt;■&lt;/span&gt; &lt;b&gt;%2&lt;/b&gt;: %3, %4&lt;br&gt;&lt;span style=&apos;color:%5&apos;&gt;■&lt;/span&gt; &lt;b&gt;%6&lt;/b&gt;: %7, %8</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;■&lt;/span&gt; &lt;b&gt;%2&lt;/b&gt;: %3, %4&lt;br&gt;&lt;span style=&apos;color:%5&apos;&gt;■&lt;/span&gt; &lt;b&gt;%6&lt;/b&gt;: %7, %8</translation>
    </message>
    <message>
        <source>Nothing recorded here</source>
        <translation>Hier ist nichts aufgezeichnet</translation>
    </message>
    <message>
        <source>The channel the position plot draws and the metrics measure</source>
        <translation>Der Kanal, den das Positionsdiagramm zeigt und die Kennwerte messen</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Measured:</source>
        <translation>&amp;Gemessen:</translation>
    </message>
    <message>
        <source> (filtered)</source>
        <translation> (gefiltert)</translation>
    </message>
    <message>
        <source>The first step of each, measured on %1; settling within ±%2 % of the step</source>
        <translation>Der erste Sprung jeder Sitzung, gemessen an %1; eingeschwungen innerhalb ±%2 % des Sprungs</translation>
    </message>
    <message>
        <source>Measured on %1; neither reference has steps</source>
        <translation>Gemessen an %1; keiner der Sollwerte hat Sprünge</translation>
    </message>
    <message>
        <source>no steps: %1 (excitation)</source>
        <translation>keine Sprünge: %1 (Anregung)</translation>
    </message>
    <message>
        <source>%1 has no steps: its reference is a %2, an excitation, and overshoot, settling and residual RMS do not apply to it. What applies is its identification: Open in Calibrate in the session browser, or Tools ▸ Calibrate…</source>
        <translation>%1 hat keine Sprünge: ihr Sollwert ist eine Anregung (%2), und Überschwingen, Einschwingen und Rest-Effektivwert gelten für sie nicht. Was gilt, ist ihre Identifikation: „In Kalibrieren öffnen“ im Fenster Sitzungen, oder Werkzeuge ▸ Kalibrieren …</translation>
    </message>
</context>
<context>
    <name>posicast::ui::FilterControls</name>
    <message>
        <source>Zero-phase filter acceleration</source>
        <translation>Beschleunigung phasenfrei filtern</translation>
    </message>
    <message>
        <source>Butterworth low-pass run forward and backward (no phase lag), as the seed did</source>
        <translation>Butterworth-Tiefpass vorwärts und rückwärts (ohne Phasenverzug), wie in der Vorlage</translation>
    </message>
    <message>
        <source>order </source>
        <translation>Ordnung </translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>cut-off</source>
        <translation>Grenzfrequenz</translation>
    </message>
</context>
<context>
    <name>posicast::ui::FrfPlot</name>
    <message>
        <source>|H| [dB re 1 %1]</source>
        <translation>|H| [dB bez. auf 1 %1]</translation>
    </message>
    <message>
        <source>phase [°]</source>
        <translation>Phase [°]</translation>
    </message>
    <message>
        <source>coherence γ² [-]</source>
        <translation>Kohärenz γ² [-]</translation>
    </message>
    <message>
        <source>frequency f [Hz]</source>
        <translation>Frequenz f [Hz]</translation>
    </message>
    <message>
        <source>mode %1: %2 Hz</source>
        <translation>Mode %1: %2 Hz</translation>
    </message>
    <message>
        <source>measured H1</source>
        <translation>gemessen H1</translation>
    </message>
    <message>
        <source>fitted model</source>
        <translation>angepasstes Modell</translation>
    </message>
    <message>
        <source>identified mode</source>
        <translation>identifizierte Mode</translation>
    </message>
    <message>
        <source>Frequency response</source>
        <translation>Frequenzgang</translation>
    </message>
    <message>
        <source>Run a calibration: the measured frequency response, the fitted model, what each shaper leaves of it and the coherence appear here.</source>
        <translation>Eine Kalibrierung ausführen: Hier erscheinen der gemessene Frequenzgang, das angepasste Modell, was jeder Former davon übrig lässt, und die Kohärenz.</translation>
    </message>
    <message>
        <source>measured PSD</source>
        <translation>gemessene Leistungsdichte</translation>
    </message>
    <message>
        <source>left by each shaper (vibration, duration):</source>
        <translation>übrig mit jedem Former (Schwingung, Dauer):</translation>
    </message>
    <message>
        <source>PSD [dB re 1 %1²/Hz]</source>
        <translation>Leistungsdichte [dB re 1 %1²/Hz]</translation>
    </message>
</context>
<context>
    <name>posicast::ui::LabBrowser</name>
    <message>
        <source>Lab library</source>
        <translation>Laborbibliothek</translation>
    </message>
    <message>
        <source>postgresql://bench1@labserver/posicast</source>
        <translation>postgresql://bench1@labserver/posicast</translation>
    </message>
    <message>
        <source>A PostgreSQL URL or connection string. The password comes from ~/.pgpass or PGPASSWORD; Posicast never stores it.</source>
        <translation>Eine PostgreSQL-URL oder Verbindungszeichenkette. Das Passwort kommt aus ~/.pgpass oder PGPASSWORD; Posicast speichert es nie.</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Server</source>
        <translation>Server</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suche</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>Prüfstand</translation>
    </message>
    <message>
        <source>Bench</source>
        <translation>Messplatz</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <source>Tag</source>
        <translation>Schlagwort</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>From (UTC)</source>
        <translation>Ab (UTC)</translation>
    </message>
    <message>
        <source>Before (UTC)</source>
        <translation>Vor (UTC)</translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation>JJJJ-MM-TT</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>Begonnen (UTC)</translation>
    </message>
    <message>
        <source>Duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Tags</source>
        <translation>Schlagwörter</translation>
    </message>
    <message>
        <source>RMS acc</source>
        <translation>RMS Beschl.</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergeben</translation>
    </message>
    <message>
        <source>Compare two</source>
        <translation>Zwei vergleichen</translation>
    </message>
    <message>
        <source>Select two sessions to compare them</source>
        <translation>Zwei Sitzungen auswählen, um sie zu vergleichen</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>Publish this bench&apos;s sessions</source>
        <translation>Sitzungen dieses Messplatzes veröffentlichen</translation>
    </message>
    <message>
        <source>Uploads every local session not yet on the server, in the background</source>
        <translation>Lädt jede lokale Sitzung, die noch nicht auf dem Server ist, im Hintergrund hoch</translation>
    </message>
    <message>
        <source>No lab server set: enter its URL and connect.</source>
        <translation>Kein Laborserver eingestellt: seine URL eingeben und verbinden.</translation>
    </message>
    <message>
        <source>Connected to %1 as bench &apos;%2&apos;%3</source>
        <translation>Verbunden mit %1 als Messplatz &apos;%2&apos;%3</translation>
    </message>
    <message>
        <source> (not encrypted: the server offers no TLS)</source>
        <translation> (unverschlüsselt: der Server bietet kein TLS an)</translation>
    </message>
    <message>
        <source>Lab server unreachable: %1</source>
        <translation>Laborserver nicht erreichbar: %1</translation>
    </message>
    <message>
        <source>Published by bench &apos;%1&apos;: read-only here</source>
        <translation>Von Messplatz &apos;%1&apos; veröffentlicht: hier nur lesbar</translation>
    </message>
    <message>
        <source>Select a session.</source>
        <translation>Eine Sitzung auswählen.</translation>
    </message>
    <message>
        <source>%1 sessions selected.</source>
        <translation>%1 Sitzungen ausgewählt.</translation>
    </message>
    <message>
        <source>Session %1 of bench &apos;%2&apos;, recorded by %3
started %4, published %5
%6 at %7 Hz, %8 frames, shaper %9</source>
        <translation>Sitzung %1 von Messplatz &apos;%2&apos;, aufgezeichnet von %3
begonnen %4, veröffentlicht %5
%6 mit %7 Hz, %8 Frames, Shaper %9</translation>
    </message>
    <message>
        <source>Published by this bench.</source>
        <translation>Von diesem Messplatz veröffentlicht.</translation>
    </message>
    <message>
        <source>Read-only: published by another bench.</source>
        <translation>Nur lesbar: von einem anderen Messplatz veröffentlicht.</translation>
    </message>
    <message>
        <source>Fetching session %1…</source>
        <translation>Sitzung %1 wird abgeholt…</translation>
    </message>
    <message>
        <source>Connected to %1 as bench &apos;%2&apos;</source>
        <translation>Verbunden mit %1 als Messplatz &apos;%2&apos;</translation>
    </message>
    <message>
        <source>Fetching session %1 failed: %2</source>
        <translation>Abholen der Sitzung %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Publishing local session %1: %2 of %3 frames</source>
        <translation>Lokale Sitzung %1 wird veröffentlicht: %2 von %3 Frames</translation>
    </message>
    <message>
        <source>Previous</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>The newer sessions of the search</source>
        <translation>Die neueren Sitzungen der Suche</translation>
    </message>
    <message>
        <source>The older sessions of the search</source>
        <translation>Die älteren Sitzungen der Suche</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s)</source>
        <translation>
            <numerusform>%n Sitzung</numerusform>
            <numerusform>%n Sitzungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Sessions %1–%2 of %3</source>
        <translation>Sitzungen %1–%2 von %3</translation>
    </message>
</context>
<context>
    <name>posicast::ui::LatenessHistogram</name>
    <message>
        <source>Wake-up lateness of the ticks (start minus deadline): how many fell into each bin, on a log scale</source>
        <translation>Aufwachverspätung der Takte (Start minus Termin): wie viele in jedes Intervall fielen, logarithmisch</translation>
    </message>
    <message>
        <source>%1m</source>
        <translation>%1m</translation>
    </message>
</context>
<context>
    <name>posicast::ui::LivePlots</name>
    <message>
        <source>&amp;Window:</source>
        <translation>&amp;Fenster:</translation>
    </message>
    <message numerus="yes">
        <source>%n s</source>
        <comment>plot window length</comment>
        <translation>
            <numerusform>%n s</numerusform>
            <numerusform>%n s</numerusform>
        </translation>
    </message>
    <message>
        <source>How much time the live plots show</source>
        <translation>Wie viel Zeit die Live-Diagramme zeigen</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Live: the plots follow the newest data. Unchecked: paused to zoom (wheel, +/-), pan (drag, arrow keys) and read values with the crosshair while the rig keeps running. Double-click a plot or press End to return to live.</source>
        <translation>Live: Die Diagramme folgen den neuesten Daten. Abgewählt: angehalten, um zu zoomen (Mausrad, +/-), zu verschieben (Ziehen, Pfeiltasten) und Werte mit dem Fadenkreuz abzulesen, während der Prüfstand weiterläuft. Doppelklick auf ein Diagramm oder Ende kehrt zu Live zurück.</translation>
    </message>
    <message>
        <source>Wheel: zoom · drag: pan · double-click: live</source>
        <translation>Mausrad: Zoom · Ziehen: Verschieben · Doppelklick: Live</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Beschleunigung</translation>
    </message>
    <message>
        <source>Estimates A, B</source>
        <translation>Schätzwerte A, B</translation>
    </message>
    <message>
        <source>Delayed input T, K1</source>
        <translation>Verzögerter Eingang T, K1</translation>
    </message>
    <message>
        <source>g</source>
        <translation>g</translation>
    </message>
    <message>
        <source>shaper on</source>
        <translation>Shaper an</translation>
    </message>
    <message>
        <source>reference r</source>
        <translation>Sollwert r</translation>
    </message>
    <message>
        <source>shaped r</source>
        <translation>geformtes r</translation>
    </message>
    <message>
        <source>measured y</source>
        <translation>gemessen y</translation>
    </message>
    <message>
        <source>payload</source>
        <translation>Nutzlast</translation>
    </message>
    <message>
        <source>desired</source>
        <translation>gewünscht</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>B [s]</source>
        <translation>B [s]</translation>
    </message>
    <message>
        <source>T [s]</source>
        <translation>T [s]</translation>
    </message>
    <message>
        <source>K1</source>
        <translation>K1</translation>
    </message>
</context>
<context>
    <name>posicast::ui::MainWindow</name>
    <message>
        <source>Posicast</source>
        <translation>Posicast</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Posicast</source>
        <translation>Ü&amp;ber Posicast</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Verbinden</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <source>Start a run on the rig (F5)</source>
        <translation>Einen Lauf auf dem Prüfstand starten (F5)</translation>
    </message>
    <message>
        <source>St&amp;op</source>
        <translation>St&amp;oppen</translation>
    </message>
    <message>
        <source>Stop the run (Shift+F5)</source>
        <translation>Den Lauf stoppen (Umschalt+F5)</translation>
    </message>
    <message>
        <source>S&amp;haper on</source>
        <translation>S&amp;haper an</translation>
    </message>
    <message>
        <source>Shaped or raw reference into the loop (F2)</source>
        <translation>Geformter oder roher Sollwert in den Regelkreis (F2)</translation>
    </message>
    <message>
        <source>&amp;EMERGENCY STOP</source>
        <translation>&amp;NOT-HALT</translation>
    </message>
    <message>
        <source>&amp;Live plots</source>
        <translation>&amp;Live-Diagramme</translation>
    </message>
    <message>
        <source>Follow the newest data, or pause the plots to inspect them (F9)</source>
        <translation>Den neuesten Daten folgen oder die Diagramme zum Untersuchen anhalten (F9)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <source>&amp;Rig</source>
        <translation>&amp;Prüfstand</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation>&amp;Anordnung zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Start nicht möglich: %1</translation>
    </message>
    <message>
        <source>Shaper on, but the method is Off: choose a method to shape r</source>
        <translation>Shaper an, aber die Methode ist Aus: eine Methode wählen, um r zu formen</translation>
    </message>
    <message>
        <source>Shaper on</source>
        <translation>Shaper an</translation>
    </message>
    <message>
        <source>Shaper off</source>
        <translation>Shaper aus</translation>
    </message>
    <message>
        <source>Shaper not changed: %1</source>
        <translation>Shaper nicht geändert: %1</translation>
    </message>
    <message>
        <source>Shaping off: r passes unchanged</source>
        <translation>Formung aus: r geht unverändert durch</translation>
    </message>
    <message>
        <source>&amp;QFT designer...</source>
        <translation>&amp;QFT-Entwurf...</translation>
    </message>
    <message>
        <source>&amp;Browse sessions...</source>
        <translation>Sitzungen &amp;durchsuchen...</translation>
    </message>
    <message numerus="yes">
        <source>New G and F sent to the rig (from the next tick). The new closed loop&apos;s %n mode(s) are in Shaping &gt; Modes to shape: Apply modes redesigns the shaper for them.</source>
        <translation>
            <numerusform>Neue G und F an den Prüfstand gesendet (ab dem nächsten Takt). Die %n Mode des neuen geschlossenen Kreises steht unter Formung unter Formen &gt; Zu formende Moden: Moden anwendengt; Zu formende Moden: „Übernehmen“ legt den Eingangsformer dafür aus.</numerusform>
            <numerusform>Neue G und F an den Prüfstand gesendet (ab dem nächsten Takt). Die %n Moden des neuen geschlossenen Kreises stehen unter Formung unter Formen &gt; Zu formende Moden: Moden anwendengt; Zu formende Moden: „Übernehmen“ legt den Eingangsformer dafür aus.</numerusform>
        </translation>
    </message>
    <message>
        <source>Record &amp;every run</source>
        <translation>&amp;Jeden Lauf aufzeichnen</translation>
    </message>
    <message>
        <source>&amp;Lab library...</source>
        <translation>&amp;Laborbibliothek...</translation>
    </message>
    <message>
        <source>Put the rig in its safe state at once (F12 always; Esc when no drop-down, dialog or editor is open)</source>
        <translation>Den Prüfstand sofort in seinen sicheren Zustand bringen (F12 immer; Esc, wenn keine Auswahlliste, kein Dialog und kein Editor offen ist)</translation>
    </message>
    <message>
        <source>&amp;Record the next run</source>
        <translation>&amp;Nächsten Lauf aufzeichnen</translation>
    </message>
    <message>
        <source>Record the next run (that one only) as a session in the library (Ctrl+R)</source>
        <translation>Den nächsten Lauf (nur diesen) als Sitzung in der Bibliothek aufzeichnen (Strg+R)</translation>
    </message>
    <message>
        <source>Record each run as a session until this is turned off (Ctrl+Shift+R)</source>
        <translation>Jeden Lauf als Sitzung aufzeichnen, bis dies ausgeschaltet wird (Strg+Umschalt+R)</translation>
    </message>
    <message>
        <source>&amp;Sessions</source>
        <translation>&amp;Sitzungen</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-HALT</translation>
    </message>
    <message>
        <source>rig fault</source>
        <translation>Prüfstandsfehler</translation>
    </message>
    <message>
        <source>shaper: %1</source>
        <translation>Shaper: %1</translation>
    </message>
    <message>
        <source>new G, F</source>
        <translation>neue G, F</translation>
    </message>
    <message>
        <source>● REC</source>
        <translation>● REC</translation>
    </message>
    <message>
        <source>This run is being recorded into %1</source>
        <translation>Dieser Lauf wird in %1 aufgezeichnet</translation>
    </message>
    <message>
        <source>○ REC every run</source>
        <translation>○ REC jeder Lauf</translation>
    </message>
    <message>
        <source>○ REC next run</source>
        <translation>○ REC nächster Lauf</translation>
    </message>
    <message>
        <source>The next run will be recorded (Sessions menu)</source>
        <translation>Der nächste Lauf wird aufgezeichnet (Menü Sitzungen)</translation>
    </message>
    <message>
        <source>not recording</source>
        <translation>keine Aufzeichnung</translation>
    </message>
    <message>
        <source>Sessions &gt; Record the next run (Ctrl+R) or Record every run (Ctrl+Shift+R)</source>
        <translation>Sitzungen &gt; Nächsten Lauf aufzeichnen (Strg+R) oder Jeden Lauf aufzeichnen (Strg+Umschalt+R)</translation>
    </message>
    <message>
        <source>Estimates reset to A = 1, B = 0 and frozen there: no adaptive tuning until Freeze is cleared</source>
        <translation>Schätzwerte auf A = 1, B = 0 zurückgesetzt und dort eingefroren: keine adaptive Abstimmung, bis Einfrieren aufgehoben wird</translation>
    </message>
    <message>
        <source>Estimates reset to A = 1, B = 0: they are learnt again from here</source>
        <translation>Schätzwerte auf A = 1, B = 0 zurückgesetzt: Sie werden von hier an neu gelernt</translation>
    </message>
    <message>
        <source>Shaper designed: %1</source>
        <translation>Shaper entworfen: %1</translation>
    </message>
    <message>
        <source>Off: r passes unchanged.</source>
        <translation>Aus: r geht unverändert durch.</translation>
    </message>
    <message>
        <source>Pole/zero: a filter, no impulses</source>
        <translation>Pol/Nullstelle: ein Filter, keine Impulse</translation>
    </message>
    <message>
        <source>Pole/zero cancellation (seed 000 Eq. 12) for ωn = %1 rad/s, ζ = %2: A = %3, B = %4 s.</source>
        <translation>Pol-Nullstellen-Kompensation (Vorlage 000, Gl. 12) für ωn = %1 rad/s, ζ = %2: A = %3, B = %4 s.</translation>
    </message>
    <message numerus="yes">
        <source>%1 on %n mode(s) (ωn = %2 rad/s): %3 impulses over %4 s.</source>
        <translation>
            <numerusform>%1 auf %n Mode (ωn = %2 rad/s): %3 Impulse über %4 s.</numerusform>
            <numerusform>%1 auf %n Moden (ωn = %2 rad/s): %3 Impulse über %4 s.</numerusform>
        </translation>
    </message>
    <message>
        <source>Shaper OFF: the raw r drives the loop. Ready: %1</source>
        <translation>Shaper AUS: Das unveränderte r führt den Regelkreis. Bereit: %1</translation>
    </message>
    <message>
        <source>In use: %1</source>
        <translation>In Betrieb: %1</translation>
    </message>
    <message>
        <source>Refused: the estimate (ωn = %1 rad/s, ζ = %2) cannot be designed for; the last good design stays.</source>
        <translation>Abgelehnt: Für den Schätzwert (ωn = %1 rad/s, ζ = %2) lässt sich nicht entwerfen; der letzte gute Entwurf bleibt.</translation>
    </message>
    <message>
        <source>Held: the estimate sits at the guard ζ = ζmax = %1 (an almost do-nothing shaper); the last good design stays.</source>
        <translation>Gehalten: Der Schätzwert liegt an der Schranke ζ = ζmax = %1 (ein fast wirkungsloser Shaper); der letzte gute Entwurf bleibt.</translation>
    </message>
    <message>
        <source>Held: the estimate sits at the guard A = A_min = %1; the last good design stays.</source>
        <translation>Gehalten: Der Schätzwert liegt an der Schranke A = A_min = %1; der letzte gute Entwurf bleibt.</translation>
    </message>
    <message>
        <source>Frozen: estimates and tuning held (clear Freeze to adapt again).</source>
        <translation>Eingefroren: Schätzwerte und Abstimmung gehalten (Einfrieren aufheben, um wieder zu adaptieren).</translation>
    </message>
    <message>
        <source>Mode 1 follows the estimate (adaptive).</source>
        <translation>Mode 1 folgt dem Schätzwert (adaptiv).</translation>
    </message>
    <message>
        <source>&amp;Robustness...</source>
        <translation>&amp;Robustheit...</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Nicht angewendet: %1</translation>
    </message>
    <message>
        <source>Applied: the rig runs the new G and F (from the next tick).</source>
        <translation>Angewendet: der Prüfstand läuft mit dem neuen G und F (ab dem nächsten Takt).</translation>
    </message>
    <message>
        <source>Fixed design (adaptive off).</source>
        <translation>Feste Auslegung (nicht adaptiv).</translation>
    </message>
    <message>
        <source>&amp;Name the recording...</source>
        <translation>Aufzeichnung &amp;benennen …</translation>
    </message>
    <message>
        <source>Name, tags and notes of the recording under way or of the next one (Ctrl+Shift+N)</source>
        <translation>Name, Schlagwörter und Notizen der laufenden oder der nächsten Aufzeichnung (Strg+Umschalt+N)</translation>
    </message>
    <message>
        <source>program: %1</source>
        <translation>Programm: %1</translation>
    </message>
    <message>
        <source>&amp;Calibrate...</source>
        <translation>&amp;Kalibrieren …</translation>
    </message>
    <message>
        <source>The Shaping dock takes %1 modes: the shaper was designed for the lowest %1 of the %2 identified.</source>
        <translation>Die Formung nimmt %1 Moden auf: Der Former wurde für die niedrigsten %1 der %2 identifizierten ausgelegt.</translation>
    </message>
    <message>
        <source>Calibrate is busy with a calibration: open session %1 again when it is done.</source>
        <translation>Kalibrieren ist mit einer Kalibrierung beschäftigt: Sitzung %1 erneut öffnen, wenn sie fertig ist.</translation>
    </message>
    <message>
        <source>%1 received: the run is stopped and the rig tripped before Posicast exits</source>
        <translation>%1 empfangen: Der Lauf wird gestoppt und der Prüfstand ausgelöst, bevor Posicast endet</translation>
    </message>
    <message>
        <source>Closing once the rig has acknowledged STOP (at most %1 ms) ...</source>
        <translation>Wird geschlossen, sobald der Prüfstand STOP bestätigt hat (höchstens %1 ms) ...</translation>
    </message>
    <message>
        <source>Stop (Shift+F5), check the rig, then start a new run.</source>
        <translation>Stoppen (Umschalt+F5), Prüfstand prüfen und dann einen neuen Lauf starten.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: the rig holds its safe state until this run ends.</source>
        <translation>NOT-HALT: Der Prüfstand hält seinen sicheren Zustand bis zum Ende dieses Laufs.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: STOP sent to the rig, waiting for its acknowledgement.</source>
        <translation>NOT-HALT: STOP an den Prüfstand gesendet, warte auf seine Bestätigung.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: %1; it holds its safe state until this run ends.</source>
        <translation>NOT-HALT: %1; er hält seinen sicheren Zustand bis zum Ende dieses Laufs.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: %1.</source>
        <translation>NOT-HALT: %1.</translation>
    </message>
    <message>
        <source>The rig did not answer STOP: %1.</source>
        <translation>Der Prüfstand hat STOP nicht beantwortet: %1.</translation>
    </message>
    <message>
        <source>no STOP acknowledgement</source>
        <translation>keine STOP-Bestätigung</translation>
    </message>
    <message>
        <source>STOP acknowledged</source>
        <translation>STOP bestätigt</translation>
    </message>
</context>
<context>
    <name>posicast::ui::MessageBanner</name>
    <message>
        <source>Dismiss</source>
        <translation>Ausblenden</translation>
    </message>
    <message>
        <source>Hide this message</source>
        <translation>Diese Meldung ausblenden</translation>
    </message>
</context>
<context>
    <name>posicast::ui::RecordingDetailsBar</name>
    <message>
        <source>The session&apos;s name in the library (empty: rig, method, date and time)</source>
        <translation>Der Name der Sitzung in der Bibliothek (leer: Prüfstand, Methode, Datum und Uhrzeit)</translation>
    </message>
    <message>
        <source>comma separated</source>
        <translation>durch Kommas getrennt</translation>
    </message>
    <message>
        <source>Tags to find the session by; they stay for the next recording</source>
        <translation>Schlagwörter, unter denen die Sitzung zu finden ist; sie bleiben für die nächste Aufzeichnung</translation>
    </message>
    <message>
        <source>what is being tried</source>
        <translation>was erprobt wird</translation>
    </message>
    <message>
        <source>Hide until the next recording (Sessions &gt; Name the recording (Ctrl+Shift+N) shows it again)</source>
        <translation>Bis zur nächsten Aufzeichnung ausblenden (Sitzungen &gt; Aufzeichnung benennen (Strg+Umschalt+N) zeigt es wieder)</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Tags:</source>
        <translation>Schlagwörter:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Notizen:</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;● REC&lt;/b&gt; session %1</source>
        <translation>&lt;b style=&apos;color:#c62828&apos;&gt;● REC&lt;/b&gt; Sitzung %1</translation>
    </message>
    <message>
        <source>Next recording</source>
        <translation>Nächste Aufzeichnung</translation>
    </message>
    <message>
        <source>rig, method, date and time</source>
        <translation>Prüfstand, Methode, Datum und Uhrzeit</translation>
    </message>
</context>
<context>
    <name>posicast::ui::ReferenceDock</name>
    <message>
        <source>Reference</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>Reference knob</source>
        <translation>Sollwert-Drehknopf</translation>
    </message>
    <message>
        <source>The operator&apos;s potentiometer: turning it sets the reference at once (arrow keys and Page Up/Down when it has focus).</source>
        <translation>Das Potentiometer des Bedieners: Drehen setzt den Sollwert sofort (Pfeiltasten und Bild auf/ab, wenn er den Fokus hat).</translation>
    </message>
    <message>
        <source>Step &amp;+</source>
        <translation>Schritt &amp;+</translation>
    </message>
    <message>
        <source>Step &amp;−</source>
        <translation>Schritt &amp;−</translation>
    </message>
    <message>
        <source>Zero</source>
        <translation>Null</translation>
    </message>
    <message>
        <source>Knob only</source>
        <translation>Nur Drehknopf</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Sprünge</translation>
    </message>
    <message>
        <source>Square wave</source>
        <translation>Rechteck</translation>
    </message>
    <message>
        <source>Set points</source>
        <translation>Sollpunkte</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>The knob and the step buttons set the reference.</source>
        <translation>Drehknopf und Schrittknöpfe setzen den Sollwert.</translation>
    </message>
    <message>
        <source>Every:</source>
        <translation>Alle:</translation>
    </message>
    <message>
        <source>Levels 0, +step, 0, −step, … (step size above)</source>
        <translation>Stufen 0, +Schritt, 0, −Schritt, … (Schrittweite oben)</translation>
    </message>
    <message>
        <source>Amplitude:</source>
        <translation>Amplitude:</translation>
    </message>
    <message>
        <source>Period:</source>
        <translation>Periode:</translation>
    </message>
    <message>
        <source>Time [s] and value pairs, times ascending, e.g. 0:0, 2:0.5, 6:-0.5</source>
        <translation>Paare aus Zeit [s] und Wert, Zeiten aufsteigend, z. B. 0:0, 2:0.5, 6:-0.5</translation>
    </message>
    <message>
        <source>t:value:</source>
        <translation>t:Wert:</translation>
    </message>
    <message>
        <source>R&amp;un program</source>
        <translation>&amp;Zurück zum Programm</translation>
    </message>
    <message>
        <source>Hand the reference back to the program (it was started with the run).</source>
        <translation>Den Sollwert an das Programm zurückgeben (es wurde mit dem Lauf gestartet).</translation>
    </message>
    <message>
        <source>Step si&amp;ze:</source>
        <translation>Schrittwe&amp;ite:</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>r = %1 %2</source>
        <translation>r = %1 %2</translation>
    </message>
    <message>
        <source>Set point &quot;%1&quot; is not time:value.</source>
        <translation>Sollpunkt „%1“ hat nicht die Form Zeit:Wert.</translation>
    </message>
    <message>
        <source>Set point &quot;%1&quot;: times must be &gt;= 0 and ascending.</source>
        <translation>Sollpunkt „%1“: Zeiten müssen &gt;= 0 und aufsteigend sein.</translation>
    </message>
    <message>
        <source>No set points given: write time:value pairs, e.g. 0:0, 2:0.5.</source>
        <translation>Keine Sollpunkte angegeben: Paare Zeit:Wert schreiben, z. B. 0:0, 2:0.5.</translation>
    </message>
    <message>
        <source>0 ↔ A</source>
        <translation>0 ↔ A</translation>
    </message>
    <message>
        <source>−A ↔ +A</source>
        <translation>−A ↔ +A</translation>
    </message>
    <message>
        <source>Levels:</source>
        <translation>Stufen:</translation>
    </message>
    <message>
        <source>Pro&amp;gram:</source>
        <translation>Pro&amp;gramm:</translation>
    </message>
    <message>
        <source>Program not changed: %1</source>
        <translation>Programm nicht geändert: %1</translation>
    </message>
    <message>
        <source>Sine sweep</source>
        <translation>Sinus-Sweep</translation>
    </message>
    <message>
        <source>Multisine</source>
        <translation>Multisinus</translation>
    </message>
    <message>
        <source>Pulse train</source>
        <translation>Pulsfolge</translation>
    </message>
    <message>
        <source>What drives the reference; changed during a run it takes over from the next tick, from the r then commanded. The knob takes over when moved. The sine sweep, multisine and pulse train excite the rig for identification.</source>
        <translation>Was den Sollwert vorgibt; während eines Laufs geändert, übernimmt es ab dem nächsten Takt, vom dann vorgegebenen r aus. Der Drehknopf übernimmt, sobald er bewegt wird. Sinus-Sweep, Multisinus und Pulsfolge regen den Prüfstand zur Identifikation an.</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>The band&apos;s upper end: below half the rig&apos;s sample rate.</source>
        <translation>Das obere Ende des Bands: unter der halben Abtastrate des Prüfstands.</translation>
    </message>
    <message>
        <source>The peak deviation from the level it swings about; the rig&apos;s excitation limit bounds it (0.5 rad on the arm, 0.3 m on the pendulum, unless the rig file says otherwise).</source>
        <translation>Die größte Abweichung von dem Niveau, um das sie schwingt; die Anregungsgrenze des Prüfstands beschränkt sie (0,5 rad am Arm, 0,3 m am Pendel, sofern die Prüfstandsdatei nichts anderes sagt).</translation>
    </message>
    <message>
        <source>How long the excitation lasts; then r rests at its level. At least four periods of the lower band edge.</source>
        <translation>Wie lange die Anregung dauert; danach ruht r auf seinem Niveau. Mindestens vier Perioden der unteren Bandgrenze.</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>Width of each pulse; auto: half a period of the upper band edge.</source>
        <translation>Breite jedes Pulses; auto: eine halbe Periode der oberen Bandgrenze.</translation>
    </message>
    <message>
        <source>Time from one pulse to the next; auto: five periods of the lower band edge, at most a quarter of the duration.</source>
        <translation>Zeit von einem Puls zum nächsten; auto: fünf Perioden der unteren Bandgrenze, höchstens ein Viertel der Dauer.</translation>
    </message>
    <message>
        <source>From:</source>
        <translation>Von:</translation>
    </message>
    <message>
        <source>To:</source>
        <translation>Bis:</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>Dauer:</translation>
    </message>
    <message>
        <source>Pulse width:</source>
        <translation>Pulsbreite:</translation>
    </message>
    <message>
        <source>Pulse period:</source>
        <translation>Pulsperiode:</translation>
    </message>
    <message>
        <source>Stop (Shift+F5) or another program cancels it.</source>
        <translation>Stopp (Umschalt+F5) oder ein anderes Programm bricht sie ab.</translation>
    </message>
    <message>
        <source>Excitation progress</source>
        <translation>Fortschritt der Anregung</translation>
    </message>
    <message>
        <source>Excitation begins in %1 s</source>
        <translation>Anregung beginnt in %1 s</translation>
    </message>
    <message>
        <source>Excitation: %1 s of %2 s</source>
        <translation>Anregung: %1 s von %2 s</translation>
    </message>
    <message>
        <source>Excitation done: r rests at its level</source>
        <translation>Anregung fertig: r ruht auf seinem Niveau</translation>
    </message>
    <message>
        <source>Excitation stopped at %1 s of %2 s</source>
        <translation>Anregung gestoppt bei %1 s von %2 s</translation>
    </message>
    <message>
        <source>Program changed at t = %1 s: it runs from the r then commanded (steps, square waves and excitations begin 1 s later, an excitation about that r; set-point times count from the change).</source>
        <translation>Programm geändert bei t = %1 s: es läuft vom dann vorgegebenen r aus (Sprünge, Rechteck und Anregungen beginnen 1 s später, eine Anregung um dieses r; Sollpunkt-Zeiten zählen ab der Änderung).</translation>
    </message>
</context>
<context>
    <name>posicast::ui::ReplayWindow</name>
    <message>
        <source>shaper on</source>
        <translation>Shaper an</translation>
    </message>
    <message>
        <source>shaper off</source>
        <translation>Shaper aus</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>estimates frozen</source>
        <translation>Schätzwerte eingefroren</translation>
    </message>
    <message>
        <source>estimates released</source>
        <translation>Schätzwerte freigegeben</translation>
    </message>
    <message>
        <source>note: %1</source>
        <translation>Notiz: %1</translation>
    </message>
    <message>
        <source>fault: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message>
        <source>Replay session %1</source>
        <translation>Sitzung %1 wiedergeben</translation>
    </message>
    <message>
        <source>Cannot replay session %1: %2</source>
        <translation>Sitzung %1 kann nicht wiedergegeben werden: %2</translation>
    </message>
    <message>
        <source>Replay: %1 (session %2)</source>
        <translation>Wiedergabe: %1 (Sitzung %2)</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Beschleunigung</translation>
    </message>
    <message>
        <source>Command</source>
        <translation>Stellgröße</translation>
    </message>
    <message>
        <source>Double-click an event to move the playhead there</source>
        <translation>Doppelklick auf ein Ereignis setzt die Wiedergabeposition dorthin</translation>
    </message>
    <message>
        <source>%1 s  %2</source>
        <translation>%1 s  %2</translation>
    </message>
    <message>
        <source>%1 s window</source>
        <translation>%1-s-Fenster</translation>
    </message>
    <message>
        <source>whole session</source>
        <translation>ganze Sitzung</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>Ereignisse</translation>
    </message>
    <message>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
    <message>
        <source>Estimates A, B</source>
        <translation>Schätzwerte A, B</translation>
    </message>
    <message>
        <source>Estimated mode ωn, ζ</source>
        <translation>Geschätzte Mode ωn, ζ</translation>
    </message>
    <message>
        <source>Delayed input T, K1</source>
        <translation>Verzögerter Eingang T, K1</translation>
    </message>
    <message>
        <source>Nothing recorded here</source>
        <translation>Hier ist nichts aufgezeichnet</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>%1 (raw)</source>
        <translation>%1 (roh)</translation>
    </message>
    <message>
        <source>%1 (filtered)</source>
        <translation>%1 (gefiltert)</translation>
    </message>
    <message>
        <source>The recorded channels: tick one to plot it</source>
        <translation>Die aufgezeichneten Kanäle: ankreuzen, um ihn zu zeichnen</translation>
    </message>
    <message>
        <source>%1 [%2] (%3)</source>
        <translation>%1 [%2] (%3)</translation>
    </message>
    <message>
        <source>The playhead: click to jump, drag to scrub</source>
        <translation>Die Abspielposition: klicken springt dorthin, ziehen fährt durch</translation>
    </message>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Abspielen</translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation>Wiedergabegeschwindigkeit</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>How much time the plots show, up to the playhead</source>
        <translation>Wie viel Zeit die Diagramme bis zur Abspielposition zeigen</translation>
    </message>
    <message>
        <source>&amp;Fit to visible data</source>
        <translation>An sichtbare &amp;Daten anpassen</translation>
    </message>
    <message>
        <source>Fit every plot&apos;s y axis to the data in view again (Home on a plot; Shift+wheel zooms one axis)</source>
        <translation>Die y-Achse jedes Diagramms wieder an die sichtbaren Daten anpassen (Pos1 in einem Diagramm; Umschalt+Mausrad zoomt eine Achse)</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <source>Write the whole session as CSV or as a MATLAB MAT-file</source>
        <translation>Die ganze Sitzung als CSV oder als MATLAB-MAT-Datei schreiben</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>Exportiert nach %1</translation>
    </message>
    <message>
        <source>Wheel: zoom · drag: pan · Shift+wheel: y axis · click a legend: hide · double-click: follow the playhead</source>
        <translation>Mausrad: zoomen · ziehen: verschieben · Umschalt+Mausrad: y-Achse · Legende anklicken: ausblenden · Doppelklick: der Abspielposition folgen</translation>
    </message>
    <message>
        <source>Channels</source>
        <translation>Kanäle</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>The filter applies to views up to %1 s; this one is drawn unfiltered from the overview.</source>
        <translation>Der Filter gilt für Ansichten bis %1 s; diese wird ungefiltert aus der Übersicht gezeichnet.</translation>
    </message>
    <message>
        <source>method: %1</source>
        <translation>Methode: %1</translation>
    </message>
    <message>
        <source>adaptation from t = %1 s</source>
        <translation>Adaption ab t = %1 s</translation>
    </message>
    <message>
        <source>ωn = %1 rad/s</source>
        <translation>ωn = %1 rad/s</translation>
    </message>
    <message>
        <source>ζ = %1</source>
        <translation>ζ = %1</translation>
    </message>
    <message>
        <source>program: %1 from session %2</source>
        <translation>Programm: %1 aus Sitzung %2</translation>
    </message>
    <message>
        <source>program: %1</source>
        <translation>Programm: %1</translation>
    </message>
    <message>
        <source>timing of the run</source>
        <translation>Zeitverhalten des Laufs</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>excitation: %1, %2 to %3 Hz, %4 s, amplitude %5</source>
        <translation>Anregung: %1, %2 bis %3 Hz, %4 s, Amplitude %5</translation>
    </message>
</context>
<context>
    <name>posicast::ui::RigDock</name>
    <message>
        <source>Rig</source>
        <translation>Prüfstand</translation>
    </message>
    <message>
        <source>Simulated flexible arm</source>
        <translation>Simulierter flexibler Arm</translation>
    </message>
    <message>
        <source>Simulated two-staged pendulum</source>
        <translation>Simuliertes Doppelpendel</translation>
    </message>
    <message>
        <source>The rig to drive. Connecting builds it; starting runs it in real time.</source>
        <translation>Der anzusteuernde Prüfstand. Verbinden baut ihn auf; Starten lässt ihn in Echtzeit laufen.</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Verbinden</translation>
    </message>
    <message>
        <source>St&amp;op</source>
        <translation>St&amp;oppen</translation>
    </message>
    <message>
        <source>Choose a rig and connect.</source>
        <translation>Einen Prüfstand wählen und verbinden.</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <source>Connected, stopped</source>
        <translation>Verbunden, gestoppt</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Rig on a serial port</source>
        <translation>Prüfstand an einer seriellen Schnittstelle</translation>
    </message>
    <message>
        <source>The serial port of the rig, or a device path to type, such as the one posicast-rigd prints.</source>
        <translation>Die serielle Schnittstelle des Prüfstands oder ein einzugebender Gerätepfad, etwa der, den posicast-rigd ausgibt.</translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation>Die seriellen Schnittstellen neu auflisten</translation>
    </message>
    <message>
        <source> Bd</source>
        <translation> Bd</translation>
    </message>
    <message>
        <source>Baud rate of a UART; USB-CDC and pseudo-terminals ignore it.</source>
        <translation>Baudrate einer UART; USB-CDC und Pseudoterminals ignorieren sie.</translation>
    </message>
    <message>
        <source>&amp;Port:</source>
        <translation>S&amp;chnittstelle:</translation>
    </message>
    <message>
        <source>&amp;Baud rate:</source>
        <translation>&amp;Baudrate:</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop waiting for the rig to answer</source>
        <translation>Nicht länger auf die Antwort des Prüfstands warten</translation>
    </message>
    <message>
        <source>Connecting ...</source>
        <translation>Verbinde ...</translation>
    </message>
    <message>
        <source>Link lost: the rig does not answer</source>
        <translation>Verbindung verloren: Der Prüfstand antwortet nicht</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Connect the chosen rig (Ctrl+K)</source>
        <translation>Den gewählten Prüfstand verbinden (Strg+K)</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Start a run from where the rig stands (F5)</source>
        <translation>Einen Lauf von der Stelle starten, an der der Prüfstand steht (F5)</translation>
    </message>
    <message>
        <source>Stop the run; the rig is told to stop (Shift+F5)</source>
        <translation>Den Lauf beenden; der Prüfstand erhält den Stopp-Befehl (Umschalt+F5)</translation>
    </message>
    <message>
        <source>R&amp;ig:</source>
        <translation>P&amp;rüfstand:</translation>
    </message>
    <message>
        <source>Rig fault: the run was stopped</source>
        <translation>Prüfstandsfehler: Der Lauf wurde beendet</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: rig tripped</source>
        <translation>NOT-HALT: Prüfstand ausgelöst</translation>
    </message>
</context>
<context>
    <name>posicast::ui::RobustnessWindow</name>
    <message>
        <source>Robustness</source>
        <translation>Robustheit</translation>
    </message>
    <message>
        <source>A rig whose file declares uncertain parameters</source>
        <translation>Ein Prüfstand, dessen Datei unsichere Parameter angibt</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Ausführen</translation>
    </message>
    <message>
        <source>Export &amp;PNG...</source>
        <translation>Als &amp;PNG exportieren...</translation>
    </message>
    <message>
        <source>Export &amp;SVG...</source>
        <translation>Als &amp;SVG exportieren...</translation>
    </message>
    <message>
        <source>Ri&amp;g:</source>
        <translation>Prüf&amp;stand:</translation>
    </message>
    <message>
        <source>Sa&amp;mples:</source>
        <translation>Stich&amp;proben:</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>Start&amp;wert:</translation>
    </message>
    <message>
        <source>V_&amp;tol:</source>
        <translation>V_&amp;tol:</translation>
    </message>
    <message>
        <source>Sensitivity on the first mode, the family&apos;s spread shaded</source>
        <translation>Empfindlichkeit auf der ersten Mode, die Streuung der Familie schattiert</translation>
    </message>
    <message>
        <source>Residual vibration over the samples</source>
        <translation>Restschwingung über die Stichproben</translation>
    </message>
    <message>
        <source>Shaper:</source>
        <translation>Shaper:</translation>
    </message>
    <message>
        <source>Sensitivity</source>
        <translation>Empfindlichkeit</translation>
    </message>
    <message>
        <source>Map</source>
        <translation>Karte</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>Histogramme</translation>
    </message>
    <message>
        <source>%1: %2 samples of %3 uncertain parameters, seed %4, %5 threads</source>
        <translation>%1: %2 Stichproben von %3 unsicheren Parametern, Startwert %4, %5 Threads</translation>
    </message>
    <message>
        <source>&lt;b&gt;Recommended: %1&lt;/b&gt;, the shortest shaper whose p95 residual vibration (%2 %) stays under %3 % over the family; it delays the reference by %4 s.</source>
        <translation>&lt;b&gt;Empfohlen: %1&lt;/b&gt;, der kürzeste Shaper, dessen p95-Restschwingung (%2 %) über die Familie unter %3 % bleibt; er verzögert die Führungsgröße um %4 s.</translation>
    </message>
    <message>
        <source>No shaper keeps the p95 residual vibration under %1 % over the family.</source>
        <translation>Kein Shaper hält die p95-Restschwingung über die Familie unter %1 %.</translation>
    </message>
    <message>
        <source>ω [rad/s] (first mode, ζ = %1)</source>
        <translation>ω [rad/s] (erste Mode, ζ = %1)</translation>
    </message>
    <message>
        <source>residual vibration V [%]</source>
        <translation>Restschwingung V [%]</translation>
    </message>
    <message>
        <source>family (%1 .. %2 rad/s)</source>
        <translation>Familie (%1 .. %2 rad/s)</translation>
    </message>
    <message>
        <source>V_tol</source>
        <translation>V_tol</translation>
    </message>
    <message>
        <source>%1 (%2 s)</source>
        <translation>%1 (%2 s)</translation>
    </message>
    <message>
        <source>residual vibration V over the first mode [%]</source>
        <translation>Restschwingung V über die erste Mode [%]</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>Stichproben</translation>
    </message>
    <message>
        <source>%1: median %2 %, p95 %3 %</source>
        <translation>%1: Median %2 %, p95 %3 %</translation>
    </message>
    <message>
        <source>Could not write %1</source>
        <translation>%1 konnte nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Export the view</source>
        <translation>Die Ansicht exportieren</translation>
    </message>
    <message>
        <source>SVG images (*.svg)</source>
        <translation>SVG-Bilder (*.svg)</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
</context>
<context>
    <name>posicast::ui::SessionBrowser</name>
    <message>
        <source>Sessions — %1</source>
        <translation>Sitzungen — %1</translation>
    </message>
    <message>
        <source>Cannot open the session library: %1</source>
        <translation>Die Sitzungsbibliothek kann nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>Search name, rig, notes, tags</source>
        <translation>Name, Prüfstand, Notizen, Schlagwörter durchsuchen</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>Begonnen (UTC)</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>Prüfstand</translation>
    </message>
    <message>
        <source>Duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Tags</source>
        <translation>Schlagwörter</translation>
    </message>
    <message>
        <source>comma separated</source>
        <translation>durch Kommas getrennt</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Delete…</source>
        <translation>Löschen…</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergeben</translation>
    </message>
    <message>
        <source>Compare two</source>
        <translation>Zwei vergleichen</translation>
    </message>
    <message>
        <source>Select two sessions to compare them</source>
        <translation>Zwei Sitzungen auswählen, um sie zu vergleichen</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Select a session.</source>
        <translation>Eine Sitzung auswählen.</translation>
    </message>
    <message>
        <source>%1 sessions selected.</source>
        <translation>%1 Sitzungen ausgewählt.</translation>
    </message>
    <message>
        <source>Session %1, %2 at %3 Hz, %4 frames, app %5
rig parameters %6
experiment %7</source>
        <translation>Sitzung %1, %2 mit %3 Hz, %4 Frames, App %5
Parameter des Versuchsstands %6
Experiment %7</translation>
    </message>
    <message>
        <source>Interrupted: the recording ended without writing its end; everything committed is readable.</source>
        <translation>Unterbrochen: die Aufzeichnung endete, ohne ihr Ende zu schreiben; alles Festgeschriebene ist lesbar.</translation>
    </message>
    <message>
        <source>Saving failed</source>
        <translation>Speichern fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1 &quot;%2&quot;</source>
        <translation>%1 „%2“</translation>
    </message>
    <message>
        <source>Delete sessions</source>
        <translation>Sitzungen löschen</translation>
    </message>
    <message>
        <source>Delete with all samples and events? This cannot be undone.

%1</source>
        <translation>Mit allen Messwerten und Ereignissen löschen? Das lässt sich nicht rückgängig machen.

%1</translation>
    </message>
    <message>
        <source>Deleting failed</source>
        <translation>Löschen fehlgeschlagen</translation>
    </message>
    <message>
        <source>sine sweep</source>
        <translation>Sinus-Sweep</translation>
    </message>
    <message>
        <source>multisine</source>
        <translation>Multisinus</translation>
    </message>
    <message>
        <source>pulse train</source>
        <translation>Pulsfolge</translation>
    </message>
    <message>
        <source>Calibration, recorded without its excitation (an older version): Calibrate identifies it over the band set there.</source>
        <translation>Kalibrierung, ohne ihre Anregung aufgezeichnet (eine ältere Version): Kalibrieren identifiziert sie über das dort eingestellte Band.</translation>
    </message>
    <message>
        <source>Calibration: %1, %2 to %3 Hz, %4 s, amplitude %5</source>
        <translation>Kalibrierung: %1, %2 bis %3 Hz, %4 s, Amplitude %5</translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation>Kalibrierung: %1</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Open in Calibrate</source>
        <translation>In Kalibrieren öffnen</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Show this calibration&apos;s modes and shapers in Tools ▸ Calibrate</source>
        <translation>Die Moden und Former dieser Kalibrierung in Werkzeuge ▸ Kalibrieren zeigen</translation>
    </message>
    <message>
        <source>Only a calibration (recorded by Tools ▸ Calibrate or posicast-cli calibrate --record) opens in Calibrate: select one</source>
        <translation>Nur eine Kalibrierung (aufgezeichnet mit Werkzeuge ▸ Kalibrieren oder posicast-cli calibrate --record) öffnet sich in Kalibrieren: eine auswählen</translation>
    </message>
</context>
<context>
    <name>posicast::ui::SessionExport</name>
    <message>
        <source>CSV (*.csv);;MATLAB (*.mat)</source>
        <translation>CSV (*.csv);;MATLAB (*.mat)</translation>
    </message>
    <message>
        <source>Export session</source>
        <translation>Sitzung exportieren</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>posicast::ui::SessionSummary</name>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>nicht aufgezeichnet</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>%1 rad/s (ζ %2)</source>
        <translation>%1 rad/s (ζ %2)</translation>
    </message>
    <message>
        <source> on 1 mode: %1</source>
        <translation> auf 1 Mode: %1</translation>
    </message>
    <message>
        <source> on %1 modes, one sequence each, convolved: %2</source>
        <translation> auf %1 Moden, je eine Folge, gefaltet: %2</translation>
    </message>
    <message>
        <source>; modes from the rig&apos;s model</source>
        <translation>; Moden aus dem Modell des Prüfstands</translation>
    </message>
    <message>
        <source>; modes from the paper</source>
        <translation>; Moden aus dem Paper</translation>
    </message>
    <message>
        <source>; modes entered by hand</source>
        <translation>; Moden von Hand eingegeben</translation>
    </message>
    <message>
        <source>; on at the start</source>
        <translation>; zu Beginn an</translation>
    </message>
    <message>
        <source>; off at the start</source>
        <translation>; zu Beginn aus</translation>
    </message>
    <message>
        <source>; tolerable vibration %1 %</source>
        <translation>; zulässige Restschwingung %1 %</translation>
    </message>
    <message>
        <source>, from %1 s</source>
        <translation>, ab %1 s</translation>
    </message>
    <message>
        <source>the knob, starting at %1</source>
        <translation>der Drehknopf, beginnend bei %1</translation>
    </message>
    <message>
        <source>steps %1, every %2 s%3%4</source>
        <translation>Sprünge %1, alle %2 s%3%4</translation>
    </message>
    <message>
        <source>, repeated</source>
        <translation>, wiederholt</translation>
    </message>
    <message>
        <source>square wave %1 + %2, period %3 s%4</source>
        <translation>Rechteck %1 + %2, Periode %3 s%4</translation>
    </message>
    <message>
        <source>, on a serial port</source>
        <translation>, an einer seriellen Schnittstelle</translation>
    </message>
    <message>
        <source>, simulated</source>
        <translation>, simuliert</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>Prüfstand</translation>
    </message>
    <message>
        <source>%1, %2 Hz</source>
        <translation>%1, %2 Hz</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>G(s) = %1&lt;br&gt;F(s) = %2</source>
        <translation>G(s) = %1&lt;br&gt;F(s) = %2</translation>
    </message>
    <message>
        <source>Shaper</source>
        <translation>Shaper</translation>
    </message>
    <message>
        <source>Adaptive</source>
        <translation>Adaptiv</translation>
    </message>
    <message>
        <source>on, from %1 s</source>
        <translation>an, ab %1 s</translation>
    </message>
    <message>
        <source>Program</source>
        <translation>Programm</translation>
    </message>
    <message>
        <source>%1 s, %2 frames</source>
        <translation>%1 s, %2 Frames</translation>
    </message>
    <message>
        <source>, until stopped</source>
        <translation>, bis zum Anhalten</translation>
    </message>
    <message>
        <source>Recorded</source>
        <translation>Aufgezeichnet</translation>
    </message>
    <message>
        <source>%1&lt;br&gt;started %2%3</source>
        <translation>%1&lt;br&gt;begonnen %2%3</translation>
    </message>
    <message>
        <source>&lt;br&gt;interrupted (no end was written)</source>
        <translation>&lt;br&gt;unterbrochen (kein Ende geschrieben)</translation>
    </message>
    <message>
        <source>Timing</source>
        <translation>Zeitverhalten</translation>
    </message>
    <message>
        <source>%1; wake-up lateness p50 %2, p99 %3, max %4; %5 missed deadlines, %6 frames dropped</source>
        <translation>%1; Weckverspätung p50 %2, p99 %3, max. %4; %5 verpasste Fristen, %6 verworfene Frames</translation>
    </message>
    <message>
        <source>Tags</source>
        <translation>Schlagwörter</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
</context>
<context>
    <name>posicast::ui::SessionTable</name>
    <message>
        <source>stopped on error</source>
        <translation>wegen Fehler angehalten</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>vollständig</translation>
    </message>
</context>
<context>
    <name>posicast::ui::ShapingDock</name>
    <message>
        <source>Shaping</source>
        <translation>Formung</translation>
    </message>
    <message>
        <source>Shaped or raw reference into the loop (F2). The shaper keeps running while off, so switching back is bumpless.</source>
        <translation>Geformter oder roher Sollwert in den Regelkreis (F2). Der Shaper läuft auch ausgeschaltet weiter, daher ist das Zurückschalten stoßfrei.</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>EI: the residual vibration tolerated at the design frequency</source>
        <translation>EI: die bei der Entwurfsfrequenz tolerierte Restschwingung</translation>
    </message>
    <message>
        <source>&amp;Adaptive (RLS)</source>
        <translation>Adap&amp;tiv (RLS)</translation>
    </message>
    <message>
        <source>Estimate A and B online and retune the shaper from them (seed 000)</source>
        <translation>A und B online schätzen und den Shaper daraus nachstellen (Vorlage 000)</translation>
    </message>
    <message>
        <source>Fr&amp;eeze</source>
        <translation>&amp;Einfrieren</translation>
    </message>
    <message>
        <source>Reset estimates</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Adaptation waits this long after the start of a run (seed 000 Fig. 7 used 2 s); Postpone pauses it for as long now.</source>
        <translation>Die Adaption wartet so lange nach dem Start eines Laufs (Vorlage 000 Abb. 7: 2 s); Aufschieben pausiert sie jetzt so lange.</translation>
    </message>
    <message>
        <source>Postpo&amp;ne</source>
        <translation>A&amp;ufschieben</translation>
    </message>
    <message>
        <source>Estimates</source>
        <translation>Schätzwerte</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>ωn</source>
        <translation>ωn</translation>
    </message>
    <message>
        <source>ζ</source>
        <translation>ζ</translation>
    </message>
    <message>
        <source>T</source>
        <translation>T</translation>
    </message>
    <message>
        <source>K1</source>
        <translation>K1</translation>
    </message>
    <message>
        <source>A = ωm²/ωn² (seed 000 Eq. 13)</source>
        <translation>A = ωm²/ωn² (Vorlage 000 Gl. 13)</translation>
    </message>
    <message>
        <source>B = 2(ζωn − ζm ωm)/ωn² [s]</source>
        <translation>B = 2(ζωn − ζm ωm)/ωn² [s]</translation>
    </message>
    <message>
        <source>Natural frequency [rad/s]</source>
        <translation>Eigenfrequenz [rad/s]</translation>
    </message>
    <message>
        <source>Damping ratio</source>
        <translation>Dämpfungsgrad</translation>
    </message>
    <message>
        <source>Delay T = π/ωd [s] (seed 000 Eq. 18)</source>
        <translation>Verzögerung T = π/ωd [s] (Vorlage 000 Gl. 18)</translation>
    </message>
    <message>
        <source>K1 = 1/(1+K)</source>
        <translation>K1 = 1/(1+K)</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>Modes to shape</source>
        <translation>Zu formende Moden</translation>
    </message>
    <message>
        <source>Mo&amp;des:</source>
        <translation>Mode&amp;nzahl:</translation>
    </message>
    <message>
        <source>ωn [rad/s]</source>
        <translation>ωn [rad/s]</translation>
    </message>
    <message>
        <source>%1.</source>
        <translation>%1.</translation>
    </message>
    <message>
        <source>Appl&amp;y modes</source>
        <translation>&amp;Übernehmen</translation>
    </message>
    <message>
        <source>Use estimate</source>
        <translation>Schätzung nutzen</translation>
    </message>
    <message>
        <source>Copy the estimated ωn and ζ into mode 1</source>
        <translation>Geschätzte ωn und ζ in Mode 1 übernehmen</translation>
    </message>
    <message>
        <source>Impulse sequence</source>
        <translation>Impulsfolge</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>Sensitivity: residual vibration</source>
        <translation>Empfindlichkeit: Restschwingung</translation>
    </message>
    <message>
        <source>ω [rad/s]</source>
        <translation>ω [rad/s]</translation>
    </message>
    <message>
        <source>V [%]</source>
        <translation>V [%]</translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation>&amp;Methode:</translation>
    </message>
    <message>
        <source>EI to&amp;lerance:</source>
        <translation>EI-To&amp;leranz:</translation>
    </message>
    <message>
        <source>Impulses</source>
        <translation>Impulse</translation>
    </message>
    <message>
        <source>Sensitivity</source>
        <translation>Empfindlichkeit</translation>
    </message>
    <message>
        <source>Shaper ON  (F2)</source>
        <translation>Shaper AN  (F2)</translation>
    </message>
    <message>
        <source>Shaper OFF  (F2)</source>
        <translation>Shaper AUS  (F2)</translation>
    </message>
    <message>
        <source> rad/s</source>
        <translation> rad/s</translation>
    </message>
    <message numerus="yes">
        <source>Impulse sequence (%n impulses)</source>
        <translation>
            <numerusform>Impulsfolge (%n Impuls)</numerusform>
            <numerusform>Impulsfolge (%n Impulse)</numerusform>
        </translation>
    </message>
    <message>
        <source>Hold the estimates and the shaper&apos;s tuning where they are (RLS stops)</source>
        <translation>Schätzwerte und Abstimmung des Shapers festhalten (RLS hält an)</translation>
    </message>
    <message>
        <source>Estimates back to A = 1, B = 0 (no shaping until they are learnt again; while frozen, the shaper stays untuned until Freeze is cleared)</source>
        <translation>Schätzwerte zurück auf A = 1, B = 0 (keine Formung, bis sie neu gelernt sind; eingefroren bleibt der Shaper unabgestimmt, bis Einfrieren aufgehoben wird)</translation>
    </message>
    <message>
        <source>Adapt after:</source>
        <translation>Adaption nach:</translation>
    </message>
    <message>
        <source>Pause adaptation now for the time on the left</source>
        <translation>Die Adaption jetzt für die links eingestellte Zeit anhalten</translation>
    </message>
    <message>
        <source>estimate</source>
        <translation>Schätzwert</translation>
    </message>
    <message>
        <source>modes</source>
        <translation>Moden</translation>
    </message>
    <message>
        <source>f [Hz]</source>
        <translation>f [Hz]</translation>
    </message>
    <message>
        <source>No run yet.</source>
        <translation>Noch kein Lauf.</translation>
    </message>
    <message>
        <source>V = %1 %</source>
        <translation>V = %1 %</translation>
    </message>
    <message>
        <source>Residual vibration of the shaper in use</source>
        <translation>Restschwingung des Shapers in Betrieb</translation>
    </message>
    <message>
        <source>Robustness...</source>
        <translation>Robustheit...</translation>
    </message>
    <message>
        <source>How the shapers hold up over the rig&apos;s uncertain family (Tools ▸ Robustness)</source>
        <translation>Wie sich die Shaper über die unsichere Familie des Prüfstands halten (Werkzeuge ▸ Robustheit)</translation>
    </message>
</context>
<context>
    <name>posicast::ui::StatsDock</name>
    <message>
        <source>Run statistics</source>
        <translation>Laufstatistik</translation>
    </message>
    <message>
        <source>Loop rate:</source>
        <translation>Taktrate:</translation>
    </message>
    <message>
        <source>Measured ticks per second against the rig&apos;s nominal rate</source>
        <translation>Gemessene Takte pro Sekunde gegenüber der Nennrate des Prüfstands</translation>
    </message>
    <message>
        <source>Jitter:</source>
        <translation>Jitter:</translation>
    </message>
    <message>
        <source>Standard deviation of the tick period, and its largest deviation</source>
        <translation>Standardabweichung der Taktperiode und ihre größte Abweichung</translation>
    </message>
    <message>
        <source>Dropped frames:</source>
        <translation>Verworfene Frames:</translation>
    </message>
    <message>
        <source>Frames the plots&apos; queue could not take (the recording is not affected)</source>
        <translation>Frames, die die Warteschlange der Diagramme nicht aufnehmen konnte (die Aufzeichnung ist nicht betroffen)</translation>
    </message>
    <message>
        <source>Tick compute:</source>
        <translation>Rechenzeit je Takt:</translation>
    </message>
    <message>
        <source>Time one pass of the pipeline takes, mean and largest</source>
        <translation>Dauer eines Durchlaufs der Pipeline, Mittel und Maximum</translation>
    </message>
    <message>
        <source>Ticks:</source>
        <translation>Takte:</translation>
    </message>
    <message>
        <source>Ticks since start</source>
        <translation>Takte seit dem Start</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>%1 Hz (nominal %2 Hz)</source>
        <translation>%1 Hz (nominal %2 Hz)</translation>
    </message>
    <message>
        <source>%1 µs (max %2 µs)</source>
        <translation>%1 µs (max. %2 µs)</translation>
    </message>
    <message>
        <source>Pacing:</source>
        <translation>Taktung:</translation>
    </message>
    <message>
        <source>The scheduling the worker thread got, and what it asked for and was refused</source>
        <translation>Das Scheduling, das der Worker-Thread bekam, und was er anforderte und nicht bekam</translation>
    </message>
    <message>
        <source>Lateness:</source>
        <translation>Verspätung:</translation>
    </message>
    <message>
        <source>Wake-up lateness of the ticks (start minus deadline): median, 99th and 99.9th percentile, largest</source>
        <translation>Aufwachverspätung der Takte (Start minus Termin): Median, 99. und 99,9. Perzentil, größte</translation>
    </message>
    <message>
        <source>Missed deadlines:</source>
        <translation>Verpasste Termine:</translation>
    </message>
    <message>
        <source>Ticks that woke more than one period after their deadline; the deadlines they missed are skipped and the phase is kept</source>
        <translation>Takte, die mehr als eine Periode nach ihrem Termin aufwachten; die verpassten Termine werden übersprungen, die Phase bleibt</translation>
    </message>
    <message>
        <source>Compute:</source>
        <translation>Rechnen:</translation>
    </message>
    <message>
        <source>One pass of the pipeline without the wait for the rig: median, 99th percentile, largest</source>
        <translation>Ein Durchlauf der Pipeline ohne das Warten auf den Prüfstand: Median, 99. Perzentil, größter</translation>
    </message>
    <message>
        <source>Rig wait:</source>
        <translation>Warten auf den Prüfstand:</translation>
    </message>
    <message>
        <source>How long each tick waited for the rig&apos;s reply: median, 99th percentile, largest</source>
        <translation>Wie lange jeder Takt auf die Antwort des Prüfstands wartete: Median, 99. Perzentil, längste</translation>
    </message>
    <message>
        <source>Real time (next run)</source>
        <translation>Echtzeit (nächster Lauf)</translation>
    </message>
    <message>
        <source>SCHED_FIFO (when permitted)</source>
        <translation>SCHED_FIFO (wenn erlaubt)</translation>
    </message>
    <message>
        <source>SCHED_OTHER, best nice value</source>
        <translation>SCHED_OTHER, bester nice-Wert</translation>
    </message>
    <message>
        <source>SCHED_FIFO needs RLIMIT_RTPRIO or CAP_SYS_NICE; without them the worker falls back to the best nice value and says so above</source>
        <translation>SCHED_FIFO braucht RLIMIT_RTPRIO oder CAP_SYS_NICE; ohne sie nimmt der Worker den besten nice-Wert und zeigt das oben an</translation>
    </message>
    <message>
        <source>SCHED_FIFO priority of the worker; the serial I/O thread runs one above</source>
        <translation>SCHED_FIFO-Priorität des Workers; der serielle E/A-Thread läuft eine darüber</translation>
    </message>
    <message>
        <source>any</source>
        <translation>beliebig</translation>
    </message>
    <message>
        <source>Pin the worker to this CPU</source>
        <translation>Den Worker an diese CPU binden</translation>
    </message>
    <message>
        <source> µs</source>
        <translation> µs</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>Busy-wait this long before each deadline instead of sleeping: less lateness, one CPU kept busy</source>
        <translation>So lange vor jedem Termin aktiv warten statt zu schlafen: weniger Verspätung, eine CPU bleibt beschäftigt</translation>
    </message>
    <message>
        <source>Policy:</source>
        <translation>Strategie:</translation>
    </message>
    <message>
        <source>Priority:</source>
        <translation>Priorität:</translation>
    </message>
    <message>
        <source>CPU:</source>
        <translation>CPU:</translation>
    </message>
    <message>
        <source>Spin tail:</source>
        <translation>Aktives Warten:</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>p50 %1 µs, p99 %2 µs, p99.9 %3 µs, max %4 µs</source>
        <translation>p50 %1 µs, p99 %2 µs, p99,9 %3 µs, max %4 µs</translation>
    </message>
    <message>
        <source>%1 (%2 ticks skipped)</source>
        <translation>%1 (%2 Takte übersprungen)</translation>
    </message>
    <message>
        <source>p50 %1 µs, p99 %2 µs, max %3 µs</source>
        <translation>p50 %1 µs, p99 %2 µs, max %3 µs</translation>
    </message>
    <message>
        <source>Hold CPU wake-up latency at 0 µs</source>
        <translation>Aufwachlatenz der CPUs bei 0 µs halten</translation>
    </message>
    <message>
        <source>Ask the kernel (/dev/cpu_dma_latency) to keep the CPUs out of deep idle states while the run lasts: wake-ups come on time, at some power; needs write access to /dev/cpu_dma_latency</source>
        <translation>Den Kernel (/dev/cpu_dma_latency) bitten, die CPUs während des Laufs aus tiefen Ruhezuständen herauszuhalten: Aufwachen kommt pünktlich, auf Kosten etwas Leistung; braucht Schreibrecht auf /dev/cpu_dma_latency</translation>
    </message>
</context>
<context>
    <name>posicast::ui::TimePlot</name>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>No data yet: connect a rig and start it.</source>
        <translation>Noch keine Daten: einen Prüfstand verbinden und starten.</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>&amp;Fit to visible data</source>
        <translation>An sichtbare &amp;Daten anpassen</translation>
    </message>
    <message>
        <source>Shown</source>
        <translation>Angezeigt</translation>
    </message>
    <message>
        <source>Fitted to the scale</source>
        <translation>Bestimmt die Skala</translation>
    </message>
</context>
<context>
    <name>posicast::ui::VibrationMap</name>
    <message>
        <source>Run the study to see the map.</source>
        <translation>Die Studie ausführen, um die Karte zu sehen.</translation>
    </message>
    <message>
        <source>frequency error ω/ωn − 1; black: V = V_tol (%1 %); dashed: the family&apos;s spread</source>
        <translation>Frequenzfehler ω/ωn − 1; schwarz: V = V_tol (%1 %); gestrichelt: die Streuung der Familie</translation>
    </message>
    <message>
        <source>damping ζ</source>
        <translation>Dämpfung ζ</translation>
    </message>
</context>
<context>
    <name>posicast::ui::Workbench</name>
    <message>
        <source>Choose a rig and connect.</source>
        <translation>Einen Prüfstand wählen und verbinden.</translation>
    </message>
    <message>
        <source>Stop the run before connecting another rig</source>
        <translation>Stoppen Sie den Lauf, bevor Sie einen anderen Prüfstand verbinden</translation>
    </message>
    <message>
        <source>choose or type a serial port</source>
        <translation>wählen Sie eine serielle Schnittstelle oder geben Sie einen Pfad ein</translation>
    </message>
    <message>
        <source>Connecting to %1 ...</source>
        <translation>Verbinde mit %1 ...</translation>
    </message>
    <message>
        <source>Connecting to %1 was cancelled.</source>
        <translation>Das Verbinden mit %1 wurde abgebrochen.</translation>
    </message>
    <message>
        <source>Connecting to %1 cancelled</source>
        <translation>Verbinden mit %1 abgebrochen</translation>
    </message>
    <message>
        <source>Cannot connect the rig: %1</source>
        <translation>Der Prüfstand lässt sich nicht verbinden: %1</translation>
    </message>
    <message numerus="yes">
        <source>%1: %2 Hz, %n mode(s) below 100 rad/s</source>
        <translation>
            <numerusform>%1: %2 Hz, %n Mode unter 100 rad/s</numerusform>
            <numerusform>%1: %2 Hz, %n Moden unter 100 rad/s</numerusform>
        </translation>
    </message>
    <message>
        <source>Connected; press Start (F5) to run</source>
        <translation>Verbunden; Starten (F5) drücken, um zu laufen</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Start nicht möglich: %1</translation>
    </message>
    <message>
        <source>connect a rig first</source>
        <translation>zuerst einen Prüfstand verbinden</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Gestoppt</translation>
    </message>
    <message>
        <source>The link to %1 is down (%2). Connect again when the rig is back.</source>
        <translation>Die Verbindung zu %1 ist unterbrochen (%2). Erneut verbinden, wenn der Prüfstand wieder da ist.</translation>
    </message>
    <message>
        <source>Press Start (F5) to run.</source>
        <translation>Starten (F5) drücken, um zu laufen.</translation>
    </message>
    <message>
        <source>The engine did not take the command (its queue is full); try again.</source>
        <translation>Der Worker hat den Befehl nicht angenommen (seine Warteschlange ist voll); bitte erneut versuchen.</translation>
    </message>
    <message>
        <source>Emergency stop: no rig is running</source>
        <translation>Not-Halt: Es läuft kein Prüfstand</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: the command queue was full, so the worker was stopped.</source>
        <translation>NOT-HALT: Die Befehlswarteschlange war voll, daher wurde der Worker gestoppt.</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <source>Adaptation will wait %1 s after the start of the next run</source>
        <translation>Die Adaption wartet %1 s nach dem Start des nächsten Laufs</translation>
    </message>
    <message>
        <source>Adaptation postponed for %1 s</source>
        <translation>Adaption um %1 s aufgeschoben</translation>
    </message>
    <message>
        <source>Start a rig first: the design goes to the running rig&apos;s outer loop.</source>
        <translation>Zuerst einen Prüfstand starten: Der Entwurf geht an den äußeren Regelkreis des laufenden Prüfstands.</translation>
    </message>
    <message>
        <source>This rig closes its own loop: there is no outer loop to send G and F to.</source>
        <translation>Dieser Prüfstand schließt seinen Regelkreis selbst: Es gibt keinen äußeren Kreis für G und F.</translation>
    </message>
    <message>
        <source>Cannot use this design on the rig: %1</source>
        <translation>Dieser Entwurf ist am Prüfstand nicht verwendbar: %1</translation>
    </message>
    <message>
        <source>Adaptation resumed</source>
        <translation>Adaption fortgesetzt</translation>
    </message>
    <message>
        <source>Recording stopped: %1. What was written is kept.</source>
        <translation>Aufzeichnung beendet: %1. Was geschrieben wurde, bleibt erhalten.</translation>
    </message>
    <message>
        <source>Cannot record: %1. The run goes on unrecorded.</source>
        <translation>Aufzeichnen nicht möglich: %1. Der Lauf geht ohne Aufzeichnung weiter.</translation>
    </message>
    <message>
        <source>The run was stopped by a rig fault at t = %1 s.</source>
        <translation>Der Lauf wurde bei t = %1 s durch einen Prüfstandsfehler beendet.</translation>
    </message>
    <message>
        <source>Press Start (F5) to run again.</source>
        <translation>Start (F5) drücken, um erneut zu laufen.</translation>
    </message>
    <message>
        <source>new G, F</source>
        <translation>neue G, F</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-HALT</translation>
    </message>
    <message>
        <source>rig fault</source>
        <translation>Prüfstandsfehler</translation>
    </message>
    <message>
        <source>Rig fault: %1. The run was stopped; Start connects to the rig again.</source>
        <translation>Prüfstandsfehler: %1. Der Lauf wurde beendet; Start verbindet erneut mit dem Prüfstand.</translation>
    </message>
    <message>
        <source>The rig reported a fault and holds its safe command. The run was stopped.</source>
        <translation>Der Prüfstand meldete einen Fehler und hält seinen sicheren Stellwert. Der Lauf wurde beendet.</translation>
    </message>
    <message>
        <source>%1 (serial)</source>
        <translation>%1 (seriell)</translation>
    </message>
    <message>
        <source>arm</source>
        <translation>Arm</translation>
    </message>
    <message>
        <source>pendulum</source>
        <translation>Pendel</translation>
    </message>
    <message>
        <source>unshaped</source>
        <translation>ungeformt</translation>
    </message>
    <message>
        <source>%1 adaptive</source>
        <translation>%1 adaptiv</translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <translation>%1, %2, %3</translation>
    </message>
    <message>
        <source>Recorded session %1 &quot;%2&quot; (%3 frames) in %4</source>
        <translation>Sitzung %1 „%2“ aufgezeichnet (%3 Frames) in %4</translation>
    </message>
    <message>
        <source>knob</source>
        <translation>Drehknopf</translation>
    </message>
    <message>
        <source>steps</source>
        <translation>Sprünge</translation>
    </message>
    <message>
        <source>square wave</source>
        <translation>Rechteck</translation>
    </message>
    <message>
        <source>set points</source>
        <translation>Sollpunkte</translation>
    </message>
    <message>
        <source>sine sweep</source>
        <translation>Sinus-Sweep</translation>
    </message>
    <message>
        <source>multisine</source>
        <translation>Multisinus</translation>
    </message>
    <message>
        <source>pulse train</source>
        <translation>Pulsfolge</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>STOP sent: waiting up to %1 ms for the rig&apos;s acknowledgement</source>
        <translation>STOP gesendet: warte bis zu %1 ms auf die Bestätigung des Prüfstands</translation>
    </message>
    <message>
        <source>rig acknowledged STOP (in %1 ms)</source>
        <translation>Prüfstand hat STOP bestätigt (nach %1 ms)</translation>
    </message>
    <message>
        <source>no acknowledgement in %1 ms: the rig&apos;s watchdog makes it safe within %2 ms</source>
        <translation>keine Bestätigung in %1 ms: Der Watchdog des Prüfstands macht ihn innerhalb von %2 ms sicher</translation>
    </message>
    <message>
        <source>%1 was sent STOP. Start connects to it again.</source>
        <translation>An %1 wurde STOP gesendet. Start verbindet erneut.</translation>
    </message>
    <message>
        <source>Stopped: %1 was sent STOP. Start connects to it again.</source>
        <translation>Angehalten: An %1 wurde STOP gesendet. Start verbindet erneut.</translation>
    </message>
</context>
<context>
    <name>posicast::ui::channels</name>
    <message>
        <source>reference</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>shaped reference</source>
        <translation>geformter Sollwert</translation>
    </message>
    <message>
        <source>desired acceleration</source>
        <translation>Sollbeschleunigung</translation>
    </message>
    <message>
        <source>estimate A</source>
        <translation>Schätzwert A</translation>
    </message>
    <message>
        <source>estimate B</source>
        <translation>Schätzwert B</translation>
    </message>
    <message>
        <source>estimated natural frequency</source>
        <translation>geschätzte Eigenkreisfrequenz</translation>
    </message>
    <message>
        <source>estimated damping</source>
        <translation>geschätzte Dämpfung</translation>
    </message>
    <message>
        <source>delay T</source>
        <translation>Verzögerung T</translation>
    </message>
    <message>
        <source>gain K1</source>
        <translation>Verstärkung K1</translation>
    </message>
    <message>
        <source>shaft set-point</source>
        <translation>Wellen-Sollwert</translation>
    </message>
    <message>
        <source>shaft angle (encoder)</source>
        <translation>Wellenwinkel (Drehgeber)</translation>
    </message>
    <message>
        <source>tip acceleration (accelerometer)</source>
        <translation>Spitzenbeschleunigung (Beschleunigungsaufnehmer)</translation>
    </message>
    <message>
        <source>motor torque</source>
        <translation>Motormoment</translation>
    </message>
    <message>
        <source>tip deflection</source>
        <translation>Spitzenauslenkung</translation>
    </message>
    <message>
        <source>shaft angle (true)</source>
        <translation>Wellenwinkel (wahr)</translation>
    </message>
    <message>
        <source>push force</source>
        <translation>Schubkraft</translation>
    </message>
    <message>
        <source>slider position</source>
        <translation>Schlittenposition</translation>
    </message>
    <message>
        <source>link 1 angle</source>
        <translation>Winkel Glied 1</translation>
    </message>
    <message>
        <source>link 2 angle</source>
        <translation>Winkel Glied 2</translation>
    </message>
    <message>
        <source>payload position</source>
        <translation>Nutzlastposition</translation>
    </message>
    <message>
        <source>payload acceleration</source>
        <translation>Nutzlastbeschleunigung</translation>
    </message>
    <message>
        <source>applied force</source>
        <translation>aufgebrachte Kraft</translation>
    </message>
    <message>
        <source>Flexible arm: DC motor under a PD loop with a thin beam (seed 000)</source>
        <translation>Flexibler Arm: Gleichstrommotor im PD-Regelkreis mit dünnem Balken (Vorlage 000)</translation>
    </message>
    <message>
        <source>Two-staged pendulum on a slider with an uncertain payload (seed 001)</source>
        <translation>Zweistufiges Pendel auf einem Schlitten mit unsicherer Nutzlast (Vorlage 001)</translation>
    </message>
</context>
<context>
    <name>posicast::ui::qft::ElementTableModel</name>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; ist keine Zahl</translation>
    </message>
    <message>
        <source>gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>integrator 1/s</source>
        <translation>Integrator 1/s</translation>
    </message>
    <message>
        <source>real pole</source>
        <translation>reeller Pol</translation>
    </message>
    <message>
        <source>real zero</source>
        <translation>reelle Nullstelle</translation>
    </message>
    <message>
        <source>complex pole pair</source>
        <translation>konjugiert komplexes Polpaar</translation>
    </message>
    <message>
        <source>complex zero pair</source>
        <translation>konjugiert komplexes Nullstellenpaar</translation>
    </message>
    <message>
        <source>lead/lag</source>
        <translation>Lead/Lag</translation>
    </message>
    <message>
        <source>notch</source>
        <translation>Kerbfilter</translation>
    </message>
    <message>
        <source>Element</source>
        <translation>Element</translation>
    </message>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>omega2 [rad/s]</source>
        <translation>omega2 [rad/s]</translation>
    </message>
    <message>
        <source>zeta</source>
        <translation>zeta</translation>
    </message>
    <message>
        <source>zeta2</source>
        <translation>zeta2</translation>
    </message>
    <message>
        <source>Edit %1 of %2 %3</source>
        <translation>%1 von %2 %3 bearbeiten</translation>
    </message>
    <message>
        <source>ω [rad/s]</source>
        <translation>ω [rad/s]</translation>
    </message>
</context>
<context>
    <name>posicast::ui::qft::NicholsChart</name>
    <message>
        <source>open-loop phase [deg]</source>
        <translation>Phase des offenen Kreises [Grad]</translation>
    </message>
    <message>
        <source>open-loop gain [dB]</source>
        <translation>Verstärkung des offenen Kreises [dB]</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>ω [rad/s]</source>
        <translation>ω [rad/s]</translation>
    </message>
</context>
<context>
    <name>posicast::ui::qft::QftDesignerWindow</name>
    <message>
        <source>|T| max</source>
        <translation>|T| max</translation>
    </message>
    <message>
        <source>|y/dO| max</source>
        <translation>|y/dO| max</translation>
    </message>
    <message>
        <source>|y/dI| max</source>
        <translation>|y/dI| max</translation>
    </message>
    <message>
        <source>tracking spread</source>
        <translation>Führungsstreuung</translation>
    </message>
    <message>
        <source>F T in [alpha, beta]</source>
        <translation>F T in [alpha, beta]</translation>
    </message>
    <message>
        <source>|G/(1+L)| max</source>
        <translation>|G/(1+L)| max</translation>
    </message>
    <message>
        <source>QFT designer</source>
        <translation>QFT-Entwurf</translation>
    </message>
    <message>
        <source>Design</source>
        <translation>Entwurf</translation>
    </message>
    <message>
        <source>Open...</source>
        <translation>Öffnen...</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Speichern...</translation>
    </message>
    <message>
        <source>Pendulum (seed 001)</source>
        <translation>Pendel (Vorlage 001)</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>|T| contours</source>
        <translation>|T|-Konturen</translation>
    </message>
    <message>
        <source>Templates</source>
        <translation>Schablonen</translation>
    </message>
    <message>
        <source>Apply to rig</source>
        <translation>Auf den Prüfstand anwenden</translation>
    </message>
    <message>
        <source>Send G and F to the running rig (taking effect at a tick boundary).</source>
        <translation>G und F an den laufenden Prüfstand senden (wirksam an einer Takt-Grenze).</translation>
    </message>
    <message>
        <source>Add %1 at %2 rad/s</source>
        <translation>%1 bei %2 rad/s hinzufügen</translation>
    </message>
    <message>
        <source>Delete the selected element</source>
        <translation>Das gewählte Element löschen</translation>
    </message>
    <message>
        <source>Drag up/down to change the gain of G; with a pole or zero selected in the table, drag left/right to move it. Right click: add or delete an element. Wheel: zoom the gain axis. Click the legend to hide a frequency.</source>
        <translation>Nach oben/unten ziehen ändert die Verstärkung von G; ist in der Tabelle ein Pol oder eine Nullstelle gewählt, verschiebt Ziehen nach links/rechts diese. Rechtsklick: ein Element hinzufügen oder löschen. Mausrad: Verstärkungsachse zoomen. Klick auf die Legende blendet eine Frequenz aus.</translation>
    </message>
    <message>
        <source>Controller G</source>
        <translation>Regler G</translation>
    </message>
    <message>
        <source>Prefilter F</source>
        <translation>Vorfilter F</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Limit [dB]</source>
        <translation>Grenze [dB]</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <source>Nominal</source>
        <translation>Nominal</translation>
    </message>
    <message>
        <source>Add parameter</source>
        <translation>Parameter hinzufügen</translation>
    </message>
    <message>
        <source>Remove parameter</source>
        <translation>Parameter entfernen</translation>
    </message>
    <message>
        <source>include the interior of the box</source>
        <translation>auch das Innere des Parameterquaders</translation>
    </message>
    <message>
        <source>Numerator (descending powers of s)</source>
        <translation>Zähler (fallende Potenzen von s)</translation>
    </message>
    <message>
        <source>Denominator (descending powers of s)</source>
        <translation>Nenner (fallende Potenzen von s)</translation>
    </message>
    <message>
        <source>Design frequencies [rad/s]</source>
        <translation>Entwurfsfrequenzen [rad/s]</translation>
    </message>
    <message>
        <source>Samples per parameter</source>
        <translation>Stützstellen je Parameter</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Worst [dB]</source>
        <translation>Ungünstigst [dB]</translation>
    </message>
    <message>
        <source>Margin [dB]</source>
        <translation>Reserve [dB]</translation>
    </message>
    <message>
        <source>L0 vs bound [dB]</source>
        <translation>L0 zur Schranke [dB]</translation>
    </message>
    <message>
        <source>Step responses of the family</source>
        <translation>Sprungantworten der Familie</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Specifications</source>
        <translation>Spezifikationen</translation>
    </message>
    <message>
        <source>Plant</source>
        <translation>Strecke</translation>
    </message>
    <message>
        <source>Margins</source>
        <translation>Reserven</translation>
    </message>
    <message>
        <source>Prefilter</source>
        <translation>Vorfilter</translation>
    </message>
    <message>
        <source>|S|</source>
        <translation>|S|</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Sprünge</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Open QFT design</source>
        <translation>QFT-Entwurf öffnen</translation>
    </message>
    <message>
        <source>QFT designs (*.json)</source>
        <translation>QFT-Entwürfe (*.json)</translation>
    </message>
    <message>
        <source>Save QFT design</source>
        <translation>QFT-Entwurf speichern</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; ist keine Zahl</translation>
    </message>
    <message>
        <source>design frequency &apos;%1&apos; is not a number</source>
        <translation>Entwurfsfrequenz &apos;%1&apos; ist keine Zahl</translation>
    </message>
    <message>
        <source>%1 of %2 plants closed-loop stable (roots) | %3 | update %4 ms</source>
        <translation>%1 von %2 Strecken im geschlossenen Kreis stabil (Wurzeln) | %3 | Aktualisierung %4 ms</translation>
    </message>
    <message>
        <source>all specs met</source>
        <translation>alle Spezifikationen erfüllt</translation>
    </message>
    <message>
        <source>dense: %1</source>
        <translation>dicht: %1</translation>
    </message>
    <message>
        <source>min |F T_i|</source>
        <translation>min |F T_i|</translation>
    </message>
    <message>
        <source>max |F T_i|</source>
        <translation>max |F T_i|</translation>
    </message>
    <message>
        <source>magnitude [dB]</source>
        <translation>Betrag [dB]</translation>
    </message>
    <message>
        <source>Prefilter fit: the design has no tracking spec</source>
        <translation>Vorfilteranpassung: der Entwurf hat keine Führungsspezifikation</translation>
    </message>
    <message>
        <source>max |S_i|</source>
        <translation>max |S_i|</translation>
    </message>
    <message>
        <source>output-disturbance limit</source>
        <translation>Grenze der Ausgangsstörung</translation>
    </message>
    <message>
        <source>Sensitivity over the family</source>
        <translation>Empfindlichkeit über die Familie</translation>
    </message>
    <message>
        <source>family</source>
        <translation>Familie</translation>
    </message>
    <message>
        <source>Replace the design</source>
        <translation>Entwurf ersetzen</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>%1 öffnen</translation>
    </message>
    <message>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message>
        <source>Remove %1</source>
        <translation>%1 entfernen</translation>
    </message>
    <message>
        <source>Drag the loop</source>
        <translation>Frequenzgang ziehen</translation>
    </message>
    <message>
        <source>Edit the plant</source>
        <translation>Strecke bearbeiten</translation>
    </message>
    <message>
        <source>|u/dI| max</source>
        <translation>|u/dI| max</translation>
    </message>
    <message>
        <source>|u/n| max</source>
        <translation>|u/n| max</translation>
    </message>
    <message>
        <source>|W S| max</source>
        <translation>|W S| max</translation>
    </message>
    <message>
        <source>The phase grid of the bounds on -360..0 deg: finer is smoother and slower</source>
        <translation>Das Phasengitter der Schranken auf -360..0 Grad: feiner ist glatter und langsamer</translation>
    </message>
    <message>
        <source>Phase step of the bounds [deg]</source>
        <translation>Phasenschritt der Schranken [Grad]</translation>
    </message>
    <message>
        <source>GM %1 dB at %2 rad/s</source>
        <translation>AR %1 dB bei %2 rad/s</translation>
    </message>
    <message>
        <source>GM inf</source>
        <translation>AR unendlich</translation>
    </message>
    <message>
        <source>PM %1 deg at %2 rad/s</source>
        <translation>PR %1 Grad bei %2 rad/s</translation>
    </message>
    <message>
        <source>PM inf</source>
        <translation>PR unendlich</translation>
    </message>
    <message>
        <source>Show the loops P_i G of every sampled plant at each design frequency (measured plants are always shown, as squares).</source>
        <translation>Die Kreise P_i G jeder abgetasteten Strecke bei jeder Entwurfsfrequenz zeigen (gemessene Strecken stehen immer da, als Quadrate).</translation>
    </message>
    <message>
        <source>Import measured plant...</source>
        <translation>Gemessene Strecke importieren...</translation>
    </message>
    <message>
        <source>Add plants given as frequency-response data: a CSV of frequency [rad/s], magnitude [dB], phase [deg] per plant case</source>
        <translation>Strecken als Frequenzgangdaten hinzufügen: je Streckenfall eine CSV aus Frequenz [rad/s], Betrag [dB], Phase [Grad]</translation>
    </message>
    <message>
        <source>Automatic shaping</source>
        <translation>Automatischer Entwurf</translation>
    </message>
    <message>
        <source>The structure of G: i integrators, z real zeros, p real poles, cz complex zero pairs, cp complex pole pairs, each with its count (&quot;z1p2&quot;, &quot;i1 z2 p3 cp1&quot;)</source>
        <translation>Die Struktur von G: i Integratoren, z reelle Nullstellen, p reelle Pole, cz konjugiert komplexe Nullstellenpaare, cp komplexe Polpaare, jeweils mit Anzahl (&quot;z1p2&quot;, &quot;i1 z2 p3 cp1&quot;)</translation>
    </message>
    <message>
        <source>from the current G</source>
        <translation>vom aktuellen G aus</translation>
    </message>
    <message>
        <source>Shape G</source>
        <translation>G entwerfen</translation>
    </message>
    <message>
        <source>Find the G of this structure that meets every bound, keeps every plant stable and has the lowest high-frequency gain</source>
        <translation>Das G dieser Struktur suchen, das jede Schranke einhält, jede Strecke stabil hält und die kleinste Hochfrequenzverstärkung hat</translation>
    </message>
    <message>
        <source>Structure of G</source>
        <translation>Struktur von G</translation>
    </message>
    <message>
        <source>lowest sufficient</source>
        <translation>kleinste ausreichende</translation>
    </message>
    <message>
        <source>Shape F</source>
        <translation>F entwerfen</translation>
    </message>
    <message>
        <source>Find F of this order that keeps |F T_i| of every plant between alpha and beta</source>
        <translation>Ein F dieser Ordnung suchen, das |F T_i| jeder Strecke zwischen α und β hält</translation>
    </message>
    <message>
        <source>Order of F</source>
        <translation>Ordnung von F</translation>
    </message>
    <message>
        <source>tracking from a step response (Mp, tr, ts)</source>
        <translation>Führung aus einer Sprungantwort (Mp, tr, ts)</translation>
    </message>
    <message>
        <source>output disturbance from a step response (peak, ts)</source>
        <translation>Ausgangsstörung aus einer Sprungantwort (peak, ts)</translation>
    </message>
    <message>
        <source>input disturbance from a step response (peak, ts)</source>
        <translation>Eingangsstörung aus einer Sprungantwort (peak, ts)</translation>
    </message>
    <message>
        <source>Remove measured plant</source>
        <translation>Gemessene Strecke entfernen</translation>
    </message>
    <message>
        <source>Measured plants</source>
        <translation>Gemessene Strecken</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>From [rad/s]</source>
        <translation>Von [rad/s]</translation>
    </message>
    <message>
        <source>To [rad/s]</source>
        <translation>Bis [rad/s]</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>ω [rad/s]</source>
        <translation>ω [rad/s]</translation>
    </message>
    <message>
        <source>Classical margins of L = P G: the nominal plant, and the smallest gain and phase margins over the sampled family</source>
        <translation>Klassische Reserven von L = P G: die nominale Strecke und die kleinste Amplituden- und Phasenreserve über die abgetastete Familie</translation>
    </message>
    <message>
        <source>Add %1 from a step response</source>
        <translation>%1 aus einer Sprungantwort hinzufügen</translation>
    </message>
    <message numerus="yes">
        <source>%n plant(s) unstable</source>
        <translation>
            <numerusform>%n Strecke instabil</numerusform>
            <numerusform>%n Strecken instabil</numerusform>
        </translation>
    </message>
    <message>
        <source>spec %1 %2 at %3 rad/s by %4 dB</source>
        <translation>Spezifikation %1 %2 bei %3 rad/s um %4 dB</translation>
    </message>
    <message numerus="yes">
        <source>%n more</source>
        <translation>
            <numerusform>%n weitere</numerusform>
            <numerusform>%n weitere</numerusform>
        </translation>
    </message>
    <message>
        <source>FAIL: %1</source>
        <translation>VERLETZT: %1</translation>
    </message>
    <message>
        <source>Nominal plant: %1</source>
        <translation>Nominale Strecke: %1</translation>
    </message>
    <message>
        <source>Worst plant: GM %1 (plant %2), PM %3 (plant %4)</source>
        <translation>Ungünstigste Strecke: AR %1 (Strecke %2), PR %3 (Strecke %4)</translation>
    </message>
    <message>
        <source>%1 dB</source>
        <translation>%1 dB</translation>
    </message>
    <message>
        <source>inf</source>
        <translation>unendlich</translation>
    </message>
    <message>
        <source>%1 deg</source>
        <translation>%1 Grad</translation>
    </message>
    <message>
        <source>%1 (spec %2)</source>
        <translation>%1 (Spezifikation %2)</translation>
    </message>
    <message>
        <source>α</source>
        <translation>α</translation>
    </message>
    <message>
        <source>β</source>
        <translation>β</translation>
    </message>
    <message>
        <source>Prefilter fit: |F T_i| over the family against α and β</source>
        <translation>Vorfilteranpassung: |F T_i| über die Familie gegen α und β</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>y (unit step)</source>
        <translation>y (Einheitssprung)</translation>
    </message>
    <message>
        <source>Apply a failing design?</source>
        <translation>Einen verletzenden Entwurf anwenden?</translation>
    </message>
    <message>
        <source>This design does not meet its specifications:
%1

Send G and F to the running rig anyway?</source>
        <translation>Dieser Entwurf erfüllt seine Spezifikationen nicht:
%1

G und F trotzdem an den laufenden Prüfstand senden?</translation>
    </message>
    <message>
        <source>Send anyway</source>
        <translation>Trotzdem senden</translation>
    </message>
    <message>
        <source>Keep the rig&apos;s loop</source>
        <translation>Regelkreis des Prüfstands behalten</translation>
    </message>
    <message>
        <source>Not applied: the design fails its specs; the rig keeps its loop.</source>
        <translation>Nicht angewendet: der Entwurf verletzt seine Spezifikationen; der Prüfstand behält seinen Regelkreis.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Automatic shaping: %1</source>
        <translation>Automatischer Entwurf: %1</translation>
    </message>
    <message>
        <source>%1 stage: %2 evaluations; best feasible G so far: high-frequency gain %3</source>
        <translation>Stufe %1: %2 Auswertungen; bestes zulässiges G bisher: Hochfrequenzverstärkung %3</translation>
    </message>
    <message>
        <source>%1 stage: %2 evaluations; no feasible G yet</source>
        <translation>Stufe %1: %2 Auswertungen; noch kein zulässiges G</translation>
    </message>
    <message>
        <source>Shaping G</source>
        <translation>G wird entworfen</translation>
    </message>
    <message>
        <source>Automatic shaping failed: %1</source>
        <translation>Automatischer Entwurf fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Automatic shaping of G cancelled after %1 evaluations; G unchanged.</source>
        <translation>Automatischer Entwurf von G nach %1 Auswertungen abgebrochen; G unverändert.</translation>
    </message>
    <message>
        <source>G shaped (%1): every bound met, high-frequency gain %2, %3 evaluations in %4 s</source>
        <translation>G entworfen (%1): jede Schranke eingehalten, Hochfrequenzverstärkung %2, %3 Auswertungen in %4 s</translation>
    </message>
    <message>
        <source>G shaped, but no G of this structure meets every bound (worst bound margin %1 dB): try more poles and zeros</source>
        <translation>G entworfen, aber kein G dieser Struktur hält jede Schranke ein (kleinste Schrankenreserve %1 dB): mehr Pole und Nullstellen versuchen</translation>
    </message>
    <message>
        <source>Shape G automatically</source>
        <translation>G automatisch entwerfen</translation>
    </message>
    <message>
        <source>Automatic shaping of F needs a tracking spec</source>
        <translation>Der automatische Entwurf von F braucht eine Führungsspezifikation</translation>
    </message>
    <message>
        <source>Order %1, %2 fits; best band margin so far %3 dB</source>
        <translation>Ordnung %1, %2 Anpassungen; beste Bandreserve bisher %3 dB</translation>
    </message>
    <message>
        <source>Shaping F</source>
        <translation>F wird entworfen</translation>
    </message>
    <message>
        <source>Automatic shaping of F cancelled; F unchanged.</source>
        <translation>Automatischer Entwurf von F abgebrochen; F unverändert.</translation>
    </message>
    <message>
        <source>F shaped (%1 poles): band margin %2 dB%3</source>
        <translation>F entworfen (%1 Pole): Bandreserve %2 dB%3</translation>
    </message>
    <message>
        <source>, still outside the band somewhere</source>
        <translation>, stellenweise noch außerhalb des Bandes</translation>
    </message>
    <message>
        <source>Shape F automatically</source>
        <translation>F automatisch entwerfen</translation>
    </message>
    <message>
        <source>Import measured plants</source>
        <translation>Gemessene Strecken importieren</translation>
    </message>
    <message>
        <source>Frequency responses (*.csv *.txt);;All files (*)</source>
        <translation>Frequenzgänge (*.csv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>%1 ist nicht lesbar: %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message numerus="yes">
        <source>Import %n measured plant(s)</source>
        <translation>
            <numerusform>%n gemessene Strecke importieren</numerusform>
            <numerusform>%n gemessene Strecken importieren</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n measured plant(s) added to the templates (squares on the chart)</source>
        <translation>
            <numerusform>%n gemessene Strecke zu den Templates hinzugefügt (Quadrate im Diagramm)</numerusform>
            <numerusform>%n gemessene Strecken zu den Templates hinzugefügt (Quadrate im Diagramm)</numerusform>
        </translation>
    </message>
    <message>
        <source>Remove measured plant %1</source>
        <translation>Gemessene Strecke %1 entfernen</translation>
    </message>
</context>
<context>
    <name>posicast::ui::qft::SpecTableModel</name>
    <message>
        <source>&apos;%1&apos; is not &apos;numerator / denominator&apos;</source>
        <translation>&apos;%1&apos; hat nicht die Form &apos;Zähler / Nenner&apos;</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>&apos;%1&apos; ist keine Zahl</translation>
    </message>
    <message>
        <source>robust stability |T|</source>
        <translation>robuste Stabilität |T|</translation>
    </message>
    <message>
        <source>output disturbance |1/(1+L)|</source>
        <translation>Ausgangsstörung |1/(1+L)|</translation>
    </message>
    <message>
        <source>input disturbance |P/(1+L)|</source>
        <translation>Eingangsstörung |P/(1+L)|</translation>
    </message>
    <message>
        <source>control effort |G/(1+L)|</source>
        <translation>Stellaufwand |G/(1+L)|</translation>
    </message>
    <message>
        <source>alpha(s) ; beta(s), each as &apos;numerator / denominator&apos; in descending powers of s</source>
        <translation>alpha(s) ; beta(s), jeweils als &apos;Zähler / Nenner&apos; in fallenden Potenzen von s</translation>
    </message>
    <message>
        <source>W(s) as &apos;numerator / denominator&apos; in descending powers of s</source>
        <translation>W(s) als &apos;Zähler / Nenner&apos; in fallenden Potenzen von s</translation>
    </message>
    <message>
        <source>Specification</source>
        <translation>Spezifikation</translation>
    </message>
    <message>
        <source>Limit [dB]</source>
        <translation>Grenze [dB]</translation>
    </message>
    <message>
        <source>From [rad/s]</source>
        <translation>Von [rad/s]</translation>
    </message>
    <message>
        <source>To [rad/s]</source>
        <translation>Bis [rad/s]</translation>
    </message>
    <message>
        <source>Edit %1 of spec %2</source>
        <translation>%1 von Spezifikation %2 bearbeiten</translation>
    </message>
    <message>
        <source>a tracking spec needs &apos;alpha ; beta&apos;</source>
        <translation>eine Führungsspezifikation braucht &apos;alpha ; beta&apos;</translation>
    </message>
    <message>
        <source>effort from input disturbance |GP/(1+L)|</source>
        <translation>Stellaufwand durch Eingangsstörung |GP/(1+L)|</translation>
    </message>
    <message>
        <source>sensor noise at u |G/(1+L)|</source>
        <translation>Messrauschen am Stelleingang |G/(1+L)|</translation>
    </message>
    <message>
        <source>weighted sensitivity |W/(1+L)| &lt;= 1</source>
        <translation>gewichtete Empfindlichkeit |W/(1+L)| &lt;= 1</translation>
    </message>
    <message>
        <source>Mp %1 %, tr %2 s, ts %3 s</source>
        <translation>Mp %1 %, tr %2 s, ts %3 s</translation>
    </message>
    <message>
        <source>peak %1, ts %2 s</source>
        <translation>peak %1, ts %2 s</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not &apos;name value&apos; (Mp, tr, ts or peak)</source>
        <translation>&apos;%1&apos; hat nicht die Form &apos;Name Wert&apos; (Mp, tr, ts oder peak)</translation>
    </message>
    <message>
        <source>unknown step figure &apos;%1&apos; (Mp, tr, ts or peak)</source>
        <translation>unbekannte Sprungkenngröße &apos;%1&apos; (Mp, tr, ts oder peak)</translation>
    </message>
    <message>
        <source>a tracking step spec needs Mp [%], tr [s] and ts [s]</source>
        <translation>eine Führungsspezifikation aus der Sprungantwort braucht Mp [%], tr [s] und ts [s]</translation>
    </message>
    <message>
        <source>a disturbance step spec needs peak and ts [s]</source>
        <translation>eine Störungsspezifikation aus der Sprungantwort braucht peak und ts [s]</translation>
    </message>
    <message>
        <source>tracking α..β</source>
        <translation>Führung α..β</translation>
    </message>
    <message>
        <source>From the step response: overshoot Mp [%], 10-90 % rise time tr [s], 2 % settling time ts [s]</source>
        <translation>Aus der Sprungantwort: Überschwingen Mp [%], Anstiegszeit 10-90 % tr [s], Ausregelzeit 2 % ts [s]</translation>
    </message>
    <message>
        <source>From the step response: peak of y after a unit disturbance step, 2 % settling time ts [s]</source>
        <translation>Aus der Sprungantwort: Spitzenwert von y nach einem Einheits-Störsprung, Ausregelzeit 2 % ts [s]</translation>
    </message>
</context>
<context>
    <name>rig</name>
    <message>
        <source>must be &quot;fifo&quot; or &quot;other&quot; (got &quot;%1&quot;)</source>
        <translation>muss &quot;fifo&quot; oder &quot;other&quot; sein (erhalten: &quot;%1&quot;)</translation>
    </message>
</context>
</TS>
