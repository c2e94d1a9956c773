<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="cs_CZ">
<context>
    <name>ParameterText</name>
    <message>
        <source>expected name = value</source>
        <translation>očekává se název = hodnota</translation>
    </message>
    <message>
        <source>a name is a letter or _ followed by letters, digits or _</source>
        <translation>název je písmeno nebo _ a za ním písmena, číslice nebo _</translation>
    </message>
    <message>
        <source>the value of %1 is not a number</source>
        <translation>hodnota %1 není číslo</translation>
    </message>
    <message>
        <source>%1 is given twice</source>
        <translation>%1 je zadán dvakrát</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source> km</source>
        <translation> km</translation>
    </message>
    <message>
        <source>%1 km/h</source>
        <translation>%1 km/h</translation>
    </message>
    <message>
        <source>w</source>
        <translation>w</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>ground</source>
        <translation>vůči zemi</translation>
    </message>
</context>
<context>
    <name>zermelo::model::CoreText</name>
    <message>
        <source>scenario.no-field</source>
        <translation>není zadán žádný vítr</translation>
    </message>
    <message>
        <source>scenario.airspeed-not-finite</source>
        <translation>vlastní rychlost V není číslo (musí být konečná)</translation>
    </message>
    <message>
        <source>scenario.airspeed-not-positive</source>
        <translation>vlastní rychlost V musí být větší než nula</translation>
    </message>
    <message>
        <source>scenario.airspeed-too-large</source>
        <translation>vlastní rychlost V je příliš velká (nejvýše %1 km/h)</translation>
    </message>
    <message>
        <source>scenario.start-not-finite</source>
        <translation>start A není bod (jeho souřadnice musí být konečné)</translation>
    </message>
    <message>
        <source>scenario.target-not-finite</source>
        <translation>cíl B není bod (jeho souřadnice musí být konečné)</translation>
    </message>
    <message>
        <source>scenario.coordinates-too-large</source>
        <translation>A nebo B leží příliš daleko (souřadnice za ±%1 km nejsou podporovány)</translation>
    </message>
    <message>
        <source>scenario.start-at-target</source>
        <translation>start A leží v cíli B: není kam letět</translation>
    </message>
    <message>
        <source>scenario.wind-not-finite-at-ends</source>
        <translation>vítr nemá v A nebo v B hodnotu (není tam konečný)</translation>
    </message>
    <message>
        <source>wind.not-finite-at</source>
        <translation>vítr nemá v %1 hodnotu (není tam konečný)</translation>
    </message>
    <message>
        <source>wind.expression-not-finite-at</source>
        <translation>%1 = %2 není konečné v x = %3 km, y = %4 km</translation>
    </message>
    <message>
        <source>wind.expression-singular-near</source>
        <translation>%1 = %2 není konečné poblíž x = %3 km, y = %4 km: vítr má v záběru singularitu</translation>
    </message>
    <message>
        <source>wind.hint-division</source>
        <translation> (dělení nulou?)</translation>
    </message>
    <message>
        <source>wind.hint-logarithm</source>
        <translation> (logaritmus nuly nebo záporného čísla?)</translation>
    </message>
    <message>
        <source>wind.hint-square-root</source>
        <translation> (odmocnina ze záporného čísla?)</translation>
    </message>
    <message>
        <source>box.invalid</source>
        <translation>oblast není platná (musí být konečná a mít min &lt; max)</translation>
    </message>
    <message>
        <source>scenario.start-in-obstacle</source>
        <translation>start A leží uvnitř bezletové zóny %1: vzducholoď tam nesmí být</translation>
    </message>
    <message>
        <source>scenario.target-in-obstacle</source>
        <translation>cíl B leží uvnitř bezletové zóny %1: vzducholoď tam nesmí letět</translation>
    </message>
    <message>
        <source>obstacle.syntax</source>
        <translation>&apos;%1&apos; není bezletová zóna (pište circle:CX,CY,R nebo polygon:X1,Y1;X2,Y2;X3,Y3…, v km)</translation>
    </message>
    <message>
        <source>obstacle.too-many</source>
        <translation>bezletových zón je příliš mnoho (nejvýše %1)</translation>
    </message>
    <message>
        <source>obstacle.circle-not-finite</source>
        <translation>bezletová zóna %1 (kruh) má střed nebo poloměr, který není číslo</translation>
    </message>
    <message>
        <source>obstacle.circle-radius</source>
        <translation>bezletová zóna %1 (kruh) potřebuje poloměr větší než nula (má %2 km)</translation>
    </message>
    <message>
        <source>obstacle.too-far</source>
        <translation>bezletová zóna %1 je příliš daleko (souřadnice za ±%2 km nejsou podporovány)</translation>
    </message>
    <message>
        <source>obstacle.polygon-too-few</source>
        <translation>bezletová zóna %1 (mnohoúhelník) potřebuje aspoň 3 vrcholy (má %2)</translation>
    </message>
    <message>
        <source>obstacle.polygon-too-many</source>
        <translation>bezletová zóna %1 (mnohoúhelník) má příliš mnoho vrcholů (nejvýše %2)</translation>
    </message>
    <message>
        <source>obstacle.polygon-not-finite</source>
        <translation>bezletová zóna %1 (mnohoúhelník) má vrchol, který není bod (jeho souřadnice musí být konečné)</translation>
    </message>
    <message>
        <source>obstacle.polygon-zero-area</source>
        <translation>bezletová zóna %1 (mnohoúhelník) neohraničuje žádnou plochu (jeho vrcholy leží na přímce)</translation>
    </message>
    <message>
        <source>obstacle.polygon-self-intersecting</source>
        <translation>bezletová zóna %1 (mnohoúhelník) protíná sama sebe (setkávají se její hrany %2 a %3; hrana k spojuje vrcholy k a k + 1)</translation>
    </message>
    <message>
        <source>obstacle.target-enclosed</source>
        <translation>B je uzavřen bezletovými zónami: žádná cesta z A k němu nevede</translation>
    </message>
    <message>
        <source>obstacle.start-enclosed</source>
        <translation>A je uzavřen bezletovými zónami: žádná cesta z něj nevede ven</translation>
    </message>
    <message>
        <source>obstacle.track-enters</source>
        <translation>vede do bezletové zóny %1 (v %2)</translation>
    </message>
    <message>
        <source>obstacle.unsupported</source>
        <translation>toto se s bezletovými zónami zatím nepočítá</translation>
    </message>
    <message>
        <source>field.unknown</source>
        <translation>větrné pole „%1“ neexistuje (známá: %2)</translation>
    </message>
    <message>
        <source>field.unknown-parameter-none</source>
        <translation>pole „%2“ nemá žádné parametry (zadáno „%1“)</translation>
    </message>
    <message>
        <source>field.unknown-parameter</source>
        <translation>pole „%2“ nemá parametr „%1“ (známé: %3)</translation>
    </message>
    <message>
        <source>field.parameter-not-finite</source>
        <translation>parametr „%1“ pole „%2“ není číslo (musí být konečný)</translation>
    </message>
    <message>
        <source>field.parameter-out-of-range</source>
        <translation>parametr „%1“ pole „%2“ je mimo rozsah (musí ležet v [%3, %4], zadáno %5)</translation>
    </message>
    <message>
        <source>field.parameter-zero</source>
        <translation>parametr „%1“ pole „%2“ nesmí být nula</translation>
    </message>
    <message>
        <source>field.argument-not-finite</source>
        <translation>%1 není číslo (musí být konečné)</translation>
    </message>
    <message>
        <source>field.shear-length-zero</source>
        <translation>h nesmí být nula (střih u = −(V/h)·y by byl nekonečný)</translation>
    </message>
    <message>
        <source>field.vortex-radius-not-positive</source>
        <translation>r0 musí být větší než nula</translation>
    </message>
    <message>
        <source>field.jet-length-zero</source>
        <translation>L nesmí být nula</translation>
    </message>
    <message>
        <source>expression.jacobian-step</source>
        <translation>krok Jacobiho matice není platný (musí být konečné kladné číslo v km)</translation>
    </message>
    <message>
        <source>expression.too-long</source>
        <translation>výraz je příliš dlouhý (přes %1 znaků)</translation>
    </message>
    <message>
        <source>expression.empty</source>
        <translation>výraz je prázdný</translation>
    </message>
    <message>
        <source>expression.unexpected-character</source>
        <translation>znak „%1“ sem nepatří</translation>
    </message>
    <message>
        <source>expression.control-character</source>
        <translation>neviditelný řídicí znak sem nepatří (kód %1)</translation>
    </message>
    <message>
        <source>expression.invalid-utf8</source>
        <translation>text není platné UTF-8</translation>
    </message>
    <message>
        <source>expression.non-ascii</source>
        <translation>znaku „%1“ program nerozumí (rozumí jen ASCII: pište * místo ·, - místo −, x^2 místo x²)</translation>
    </message>
    <message>
        <source>expression.unmatched-close</source>
        <translation>„)“ nemá odpovídající „(“</translation>
    </message>
    <message>
        <source>expression.top-level-comma</source>
        <translation>„,“ stojí mimo argumenty funkce (očekává se jedna hodnota)</translation>
    </message>
    <message>
        <source>expression.assignment</source>
        <translation>„=“ není dovoleno (přiřazuje; porovnání se píše ==)</translation>
    </message>
    <message>
        <source>expression.unclosed</source>
        <translation>„(“ není nikdy uzavřena</translation>
    </message>
    <message>
        <source>expression.unknown-name</source>
        <translation>neznámé jméno „%1“</translation>
    </message>
    <message>
        <source>expression.unknown-function</source>
        <translation>neznámá funkce „%1“</translation>
    </message>
    <message>
        <source>expression.unknown-names</source>
        <translation>neznámá jména %1</translation>
    </message>
    <message>
        <source>expression.known-names</source>
        <translation> (proměnné jsou x, y a t, konstanty pi a e)</translation>
    </message>
    <message>
        <source>expression.known-names-one-parameter</source>
        <translation> (proměnné jsou x, y a t, konstanty pi a e, parametr %1)</translation>
    </message>
    <message>
        <source>expression.known-names-parameters</source>
        <translation> (proměnné jsou x, y a t, konstanty pi a e, parametry %1)</translation>
    </message>
    <message>
        <source>expression.needs-parentheses</source>
        <translation>funkce „%1“ potřebuje argumenty v závorkách</translation>
    </message>
    <message>
        <source>expression.syntax</source>
        <translation>výraz nelze přečíst (%1)</translation>
    </message>
    <message>
        <source>expression.cannot-parse</source>
        <translation>výraz nelze přečíst</translation>
    </message>
    <message>
        <source>expression.one-value</source>
        <translation>výraz dává několik hodnot (očekává se jedna)</translation>
    </message>
    <message>
        <source>expression.out-of-memory</source>
        <translation>nedostatek paměti</translation>
    </message>
    <message>
        <source>expression.parameter-too-long</source>
        <translation>parametr „%1“ má příliš dlouhé jméno (přes %2 znaků)</translation>
    </message>
    <message>
        <source>expression.parameter-not-name</source>
        <translation>parametr „%1“ není jméno (písmeno nebo _ a za ním písmena, číslice nebo _)</translation>
    </message>
    <message>
        <source>expression.parameter-variable</source>
        <translation>parametr „%1“ je proměnná pole</translation>
    </message>
    <message>
        <source>expression.parameter-constant</source>
        <translation>parametr „%1“ je vestavěná konstanta</translation>
    </message>
    <message>
        <source>expression.parameter-function</source>
        <translation>parametr „%1“ je jméno funkce</translation>
    </message>
    <message>
        <source>expression.parameter-not-finite</source>
        <translation>parametr „%1“ není číslo (musí být konečný)</translation>
    </message>
    <message>
        <source>solver.cancelled</source>
        <translation>zrušeno</translation>
    </message>
    <message>
        <source>solver.heading-samples</source>
        <translation>příliš málo nebo příliš mnoho směrů letu (headingSamples musí ležet v [%1, %2])</translation>
    </message>
    <message>
        <source>solver.time-bound</source>
        <translation>časová mez není platná (musí být kladná a konečná)</translation>
    </message>
    <message>
        <source>solver.integration-failed-everywhere</source>
        <translation>z A nejde spočítat žádnou trasu (integrace selhala pro všechny směry letu: limit kroků nebo vítr, který není konečný)</translation>
    </message>
    <message>
        <source>solver.time-limit</source>
        <translation>časový limit není platný (musí být kladný a konečný)</translation>
    </message>
    <message>
        <source>solver.no-extremal</source>
        <translation>žádná extremála z A nedosáhne B do T_max = %1 h</translation>
    </message>
    <message>
        <source>solver.grid-finds-no-way</source>
        <translation> a ani řešení na mřížce kolem A a B cestu do B nenachází</translation>
    </message>
    <message>
        <source>solver.grid-beyond-time-bound</source>
        <translation>; řešení na mřížce dosáhne B asi za %1 h, za touto mezí</translation>
    </message>
    <message>
        <source>solver.grid-only</source>
        <translation>řešení na mřížce dosáhne B asi za %1 h, ale přesnou extremálu přes A a B z něj upřesnit nešlo: dráhy z A závisí na směru letu příliš citlivě</translation>
    </message>
    <message>
        <source>solver.search-budget-invalid</source>
        <translation>rozpočet práce hledání je příliš malý (potřebuje aspoň 2 paprsky, 1 Newtonův krok a 1 integrační krok)</translation>
    </message>
    <message>
        <source>solver.search-cut</source>
        <translation>; hledání ukončil časový limit %1 s</translation>
    </message>
    <message>
        <source>solver.search-budget</source>
        <translation>; hledání se zastavilo na svém rozpočtu práce, po %1 paprscích a %2 integračních krocích</translation>
    </message>
    <message>
        <source>grid.nodes</source>
        <translation>mřížka funkce hodnoty potřebuje mezi 2 a %1 uzly na stranu</translation>
    </message>
    <message>
        <source>grid.stencil</source>
        <translation>poloměr šablony řešiče na mřížce musí ležet v [%1, %2]</translation>
    </message>
    <message>
        <source>grid.route-cells</source>
        <translation>cesta na mřížce potřebuje mezi %1 a %2 buňkami</translation>
    </message>
    <message>
        <source>solver.minimum-principle-rejected</source>
        <translation>; trasy přes B porušující princip minima: %1</translation>
    </message>
    <message>
        <source>solver.integration-failed-for</source>
        <translation>; integrace selhala pro %1 z %2 směrů letu</translation>
    </message>
    <message>
        <source>solver.not-certified-obstacles</source>
        <translation>dráha obchází bezletové zóny: její optimalita není ověřena (důkaz kolem zón zde neplatí: vítr se mění s časem, B leží na okraji zóny nebo některá buňka zůstala otevřená; kontroluje ji mřížka, která zóny respektuje, a nejrychlejší dráha bez ohledu na zóny je dokázaná dolní mez)</translation>
    </message>
    <message>
        <source>solver.zone-search-no-path</source>
        <translation>žádná dráha kolem bezletových zón nedosáhne B do %1 h</translation>
    </message>
    <message>
        <source>solver.lead-no-path</source>
        <translation>trasa z A do B nebyla nalezena</translation>
    </message>
    <message>
        <source>solver.lead-unreachable</source>
        <translation>B nelze z A dosáhnout</translation>
    </message>
    <message>
        <source>solver.lead-wind-away</source>
        <translation>vítr fouká od B rychleji, než vzducholoď letí</translation>
    </message>
    <message>
        <source>solver.lead-beyond-bound</source>
        <translation>žádná trasa nedosáhne B v prohledaném čase</translation>
    </message>
    <message>
        <source>solver.lead-no-exact-path</source>
        <translation>přesnou optimální trasu nešlo najít</translation>
    </message>
    <message>
        <source>solver.lead-wind-singular</source>
        <translation>vítr není na většině tras konečný, např. poblíž %1</translation>
    </message>
    <message>
        <source>closed-form.shear-only</source>
        <translation>analytické řešení platí jen pro lineární střih větru</translation>
    </message>
    <message>
        <source>closed-form.target-off-axis</source>
        <translation>analytické řešení vyžaduje cíl B na bezvětrné přímce y = 0</translation>
    </message>
    <message>
        <source>closed-form.airspeed-mismatch</source>
        <translation>lineární střih byl sestaven pro jinou vlastní rychlost, než má scénář</translation>
    </message>
    <message>
        <source>closed-form.straight-only</source>
        <translation>analytické řešení po přímce platí jen pro bezvětří a stálý vítr</translation>
    </message>
    <message>
        <source>closed-form.none</source>
        <translation>tento vítr nemá analytické řešení („%1“ s tímto cílem: má ho jen bezvětří, stálý vítr a lineární střih s B na y = 0)</translation>
    </message>
    <message>
        <source>closed-form.shear-time-bound</source>
        <translation>žádná trasa nedosáhne B v časové mezi (žádná extremála lineárního střihu nedosáhne B do T_max = %1 h)</translation>
    </message>
    <message>
        <source>closed-form.uniform-unreachable</source>
        <translation>vítr fouká od B rychleji, než vzducholoď letí (vítr, %1 km/h, je nejméně tak rychlý jako vlastní rychlost V = %2 km/h a A leží mimo kužel startů, z nichž lze B dosáhnout)</translation>
    </message>
    <message>
        <source>closed-form.uniform-time-bound</source>
        <translation>let trvá déle než časová mez (přímý let potřebuje víc než T_max = %1 h)</translation>
    </message>
    <message>
        <source>baseline.samples</source>
        <translation>srovnávací trasa potřebuje 2 až %1 vzorků</translation>
    </message>
    <message>
        <source>baseline.max-time</source>
        <translation>největší čas letu není platný (musí být konečný a nezáporný; 0 jej zvolí automaticky)</translation>
    </message>
    <message>
        <source>baseline.pursuit-blown-away</source>
        <translation>vítr ji odnáší pryč od B (do t = %1 h dál než 100 × |AB|)</translation>
    </message>
    <message>
        <source>baseline.pursuit-stalls</source>
        <translation>vítr ji drží na místě v %1 (vítr tam ruší vlastní rychlost)</translation>
    </message>
    <message>
        <source>baseline.pursuit-timeout</source>
        <translation>B nedosáhne včas (v T_max = %1 h je stále %3 km od B, v %2)</translation>
    </message>
    <message>
        <source>baseline.pursuit-step-limit</source>
        <translation>její trasu nešlo spočítat do konce (integrace se zastavila po %1 krocích v %2)</translation>
    </message>
    <message>
        <source>baseline.pursuit-integration-failed</source>
        <translation>její trasu nešlo spočítat (integrace selhala v %1)</translation>
    </message>
    <message>
        <source>baseline.cross-wind</source>
        <translation>boční vítr ji odfoukne z přímky (v %1 je rychlejší než vlastní rychlost)</translation>
    </message>
    <message>
        <source>baseline.head-wind</source>
        <translation>protivítr ji zadrží (v %1 nedovolí žádnou rychlost vůči zemi směrem k B)</translation>
    </message>
    <message>
        <source>family.members</source>
        <translation>rodina extremál potřebuje 1 až %1 členů</translation>
    </message>
    <message>
        <source>family.samples</source>
        <translation>člen rodiny potřebuje 2 až %1 vzorků</translation>
    </message>
    <message>
        <source>family.too-large</source>
        <translation>rodina s tolika členy × vzorky je nesmyslně velká</translation>
    </message>
    <message>
        <source>family.duration</source>
        <translation>doba trvání rodiny musí být kladná a konečná</translation>
    </message>
    <message>
        <source>family.bounds</source>
        <translation>hranice rodiny musí být platná oblast</translation>
    </message>
    <message>
        <source>family.arrival</source>
        <translation>rodina extremál do B ve větru, který se mění s časem, potřebuje čas příletu do B (konečný čas hodin v rozmezí ±%1 h)</translation>
    </message>
    <message>
        <source>family.diffracted-rays</source>
        <translation>vějíř kolem bezletové zóny potřebuje 0 až %1 paprsků a nejvýše milion vzorků celkem</translation>
    </message>
    <message>
        <source>map.grid-size</source>
        <translation>mřížka mapy času do cíle potřebuje 1 až %1 buněk na stranu</translation>
    </message>
    <message>
        <source>map.grid-box</source>
        <translation>oblast mřížky mapy času do cíle musí být konečná s xMin &lt; xMax a yMin &lt; yMax</translation>
    </message>
    <message>
        <source>map.headings</source>
        <translation>mapa času do cíle potřebuje 3 až %1 směrů letu</translation>
    </message>
    <message>
        <source>map.samples</source>
        <translation>mapa času do cíle potřebuje 2 až %1 vzorků na extremálu</translation>
    </message>
    <message>
        <source>map.too-large</source>
        <translation>mapa času do cíle s tolika směry × vzorky je nesmyslně velká</translation>
    </message>
    <message>
        <source>map.horizon</source>
        <translation>horizont mapy času do cíle musí být konečný a nezáporný</translation>
    </message>
    <message>
        <source>integration.duration</source>
        <translation>doba integrace musí být kladná a konečná</translation>
    </message>
    <message>
        <source>integration.samples</source>
        <translation>integrovaná trasa potřebuje nejméně 2 vzorky</translation>
    </message>
    <message>
        <source>fan.rays</source>
        <translation>vějíř Jacobiho polí potřebuje %1 až %2 paprsků</translation>
    </message>
    <message>
        <source>jacobi.direction</source>
        <translation>směr Jacobiho pole je +1 (z A) nebo -1 (do B)</translation>
    </message>
    <message>
        <source>caustic.order</source>
        <translation>kaustika potřebuje konjugované body alespoň prvního řádu</translation>
    </message>
    <message>
        <source>corridor.fractions</source>
        <translation>podíly vrstevnic koridoru musí ležet v (0, %1]</translation>
    </message>
    <message>
        <source>corridor.optimal-time</source>
        <translation>optimální čas koridoru musí být kladný a konečný (nebo nezadaný)</translation>
    </message>
    <message>
        <source>contour.values</source>
        <translation>hodnot vrstevnice musí být tolik, kolik má její mřížka uzlů</translation>
    </message>
    <message>
        <source>wind-file.unreadable</source>
        <translation>soubor větru %1 nelze přečíst</translation>
    </message>
    <message>
        <source>wind-file.unknown-format</source>
        <translation>%1 není soubor větru, který tento program čte (mřížka CSV, NetCDF nebo GRIB)</translation>
    </message>
    <message>
        <source>wind-csv.no-header</source>
        <translation>%1 nemá hlavičku: jeho první řádek musí pojmenovat sloupce, např. x,y,u,v nebo x,y,t,u,v</translation>
    </message>
    <message>
        <source>wind-csv.bad-header</source>
        <translation>%1: sloupec „%2“ hlavičky není jméno s nepovinnou jednotkou, např. u [m/s]</translation>
    </message>
    <message>
        <source>wind-csv.unknown-column</source>
        <translation>%1: hlavička jmenuje sloupec „%2“, který není žádný z x, y, t, u, v</translation>
    </message>
    <message>
        <source>wind-csv.repeated-column</source>
        <translation>%1: hlavička jmenuje sloupec „%2“ dvakrát</translation>
    </message>
    <message>
        <source>wind-csv.missing-column</source>
        <translation>%1: hlavička nemá sloupec „%2“ (x, y, u a v jsou nutné, t je nepovinné)</translation>
    </message>
    <message>
        <source>wind-csv.unknown-unit</source>
        <translation>%1: jednotka „%3“ sloupce %2 není známá (známé: %4)</translation>
    </message>
    <message>
        <source>wind-csv.line-too-long</source>
        <translation>%1, řádek %2: řádek je delší než %3 znaků</translation>
    </message>
    <message>
        <source>wind-csv.too-many-rows</source>
        <translation>%1 má víc než %2 řádků, mez souboru větru CSV (větší mřížky patří do souboru NetCDF)</translation>
    </message>
    <message>
        <source>wind-csv.field-count</source>
        <translation>%1, řádek %2: %4 hodnot tam, kde hlavička jmenuje %3 sloupců</translation>
    </message>
    <message>
        <source>wind-csv.not-number</source>
        <translation>%1, řádek %2: hodnota %3 „%4“ není číslo</translation>
    </message>
    <message>
        <source>wind-csv.hole</source>
        <translation>%1, řádek %2: hodnota %3 chybí nebo není konečná (mřížka má v tom místě díru)</translation>
    </message>
    <message>
        <source>wind-csv.no-rows</source>
        <translation>%1 má hlavičku, ale žádné řádky dat</translation>
    </message>
    <message>
        <source>wind-csv.repeated-node</source>
        <translation>%1, řádek %2: uzel tohoto řádku už byl zadán na řádku %3</translation>
    </message>
    <message>
        <source>wind-csv.missing-node</source>
        <translation>%1 není úplná mřížka: chybí řádek pro uzel %2 v čase t = %3 h (chybí %4 uzlů)</translation>
    </message>
    <message>
        <source>wind-grid.uneven</source>
        <translation>%1: souřadnice %2 nejsou rovnoměrně rozložené (%3 tam, kde se čekalo %4): je třeba pravidelná mřížka</translation>
    </message>
    <message>
        <source>wind-grid.too-few-nodes</source>
        <translation>%1: mřížka větru má %3 × %4 uzlů; kubický splajn potřebuje aspoň %2 podél x i podél y</translation>
    </message>
    <message>
        <source>wind-grid.no-layer</source>
        <translation>%1: mřížka větru nemá žádnou časovou vrstvu</translation>
    </message>
    <message>
        <source>wind-grid.too-large</source>
        <translation>%1: mřížka větru má víc než %2 uzlů (x · y · t), mez paměti</translation>
    </message>
    <message>
        <source>wind-grid.sizes</source>
        <translation>%1: hodnoty mřížky větru neodpovídají její velikosti</translation>
    </message>
    <message>
        <source>wind-grid.spacing</source>
        <translation>%1: počátek a krok mřížky větru musí být konečné, krok kladný</translation>
    </message>
    <message>
        <source>wind-grid.times</source>
        <translation>%1: časy mřížky větru musí být konečné a rostoucí</translation>
    </message>
    <message>
        <source>wind-grid.hole</source>
        <translation>%1: vítr v bodě %2, t = %3 h chybí nebo není konečný (mřížka má v tom místě díru)</translation>
    </message>
    <message>
        <source>wind-grid.too-strong</source>
        <translation>%1: vítr v bodě %2, t = %3 h má složku %4 km/h, víc než %5 km/h, které mřížka větru smí mít</translation>
    </message>
    <message>
        <source>wind-netcdf.error</source>
        <translation>%1: knihovna NetCDF ho nedokáže přečíst (%2)</translation>
    </message>
    <message>
        <source>wind-netcdf.no-wind</source>
        <translation>%1 nemá vítr: žádnou dvojici proměnných se standardními jmény eastward_wind a northward_wind, x_wind a y_wind nebo rychlostmi mořské vody, ani proměnné jménem u a v, u10 a v10</translation>
    </message>
    <message>
        <source>wind-netcdf.shape</source>
        <translation>%1: proměnné větru %2 a %3 nemají stejné dimenze</translation>
    </message>
    <message>
        <source>wind-netcdf.dimensions</source>
        <translation>%1: proměnná %2 musí ležet na (time,) y, x; její dimenze %3 mezi ně nepatří (jiné dimenze musí mít délku 1)</translation>
    </message>
    <message>
        <source>wind-netcdf.no-coordinate</source>
        <translation>%1: dimenze %2 nemá souřadnicovou proměnnou, takže není známo, kde leží její uzly</translation>
    </message>
    <message>
        <source>wind-file.unknown-units</source>
        <translation>%1: jednotky „%3“ proměnné %2 nejsou známé (známé: %4)</translation>
    </message>
    <message>
        <source>wind-netcdf.hole</source>
        <translation>%1: %2 nemá hodnotu v bodě %3, t = %4 h (_FillValue nebo missing_value: mřížka má v tom místě díru)</translation>
    </message>
    <message>
        <source>wind-grid.mixed-units</source>
        <translation>%1: jedna vodorovná osa je ve stupních a druhá v km nebo m</translation>
    </message>
    <message>
        <source>wind-grid.latitude</source>
        <translation>%1: zeměpisné šířky přesahují ±90°</translation>
    </message>
    <message>
        <source>wind-grib.error</source>
        <translation>%1: ecCodes ho nedokáže přečíst (%2)</translation>
    </message>
    <message>
        <source>wind-grib.no-wind</source>
        <translation>%1 nemá vítr v 10 m: žádné zprávy 10u a 10v (ani u a v 10 m nad zemí)</translation>
    </message>
    <message>
        <source>wind-grib.grid</source>
        <translation>%1: vítr je na mřížce typu %2; čtou se jen pravidelné mřížky zeměpisné délky a šířky (regular_ll)</translation>
    </message>
    <message>
        <source>wind-grib.mismatch</source>
        <translation>%1: zprávy větru neleží všechny na stejné mřížce</translation>
    </message>
    <message>
        <source>wind-grib.unpaired</source>
        <translation>%1: v čase %2 h není právě jedna zpráva u a jedna v</translation>
    </message>
    <message>
        <source>wind-grib.hole</source>
        <translation>%1: %2 nemá hodnotu v bodě %3 (chybějící hodnota: mřížka má v tom místě díru)</translation>
    </message>
    <message>
        <source>wind-file.route-leaves-data</source>
        <translation>nejrychlejší trasa opouští data větru v bodě %1 (t = %2 h): data o větru v tom místě nic neříkají</translation>
    </message>
    <message>
        <source>unexpected</source>
        <translation>neočekávaná chyba: %1</translation>
    </message>
    <message>
        <source>preset.calm.title</source>
        <translation>Bezvětří</translation>
    </message>
    <message>
        <source>preset.calm.formula</source>
        <translation>w = 0 (všude bezvětří)</translation>
    </message>
    <message>
        <source>preset.uniform.title</source>
        <translation>Stálý vítr</translation>
    </message>
    <message>
        <source>preset.uniform.formula</source>
        <translation>u = u0, v = v0 (všude stejný vítr)</translation>
    </message>
    <message>
        <source>preset.uniform.u0</source>
        <translation>vítr ve směru +x (km/h)</translation>
    </message>
    <message>
        <source>preset.uniform.v0</source>
        <translation>vítr ve směru +y (km/h)</translation>
    </message>
    <message>
        <source>preset.linear-shear.title</source>
        <translation>Lineární střih větru (článek)</translation>
    </message>
    <message>
        <source>preset.linear-shear.formula</source>
        <translation>u = −(V/h)·y, v = 0 (vítr roste lineárně s y)</translation>
    </message>
    <message>
        <source>preset.linear-shear.h</source>
        <translation>délka střihu: |u| = V při |y| = h (km)</translation>
    </message>
    <message>
        <source>preset.rotation.title</source>
        <translation>Rotace jako tuhé těleso</translation>
    </message>
    <message>
        <source>preset.rotation.formula</source>
        <translation>w = ω·(−(y − cy), x − cx) (otáčení kolem středu)</translation>
    </message>
    <message>
        <source>preset.rotation.omega</source>
        <translation>úhlová rychlost, proti směru hodinových ručiček &gt; 0 (1/h)</translation>
    </message>
    <message>
        <source>preset.rotation.cx</source>
        <translation>střed x (km)</translation>
    </message>
    <message>
        <source>preset.rotation.cy</source>
        <translation>střed y (km)</translation>
    </message>
    <message>
        <source>preset.vortex.title</source>
        <translation>Hladký vír</translation>
    </message>
    <message>
        <source>preset.vortex.formula</source>
        <translation>w = k·(−(y − cy), x − cx)·exp(−r²/r0²) (vír s jádrem o poloměru r0)</translation>
    </message>
    <message>
        <source>preset.vortex.k</source>
        <translation>síla víru (1/h)</translation>
    </message>
    <message>
        <source>preset.vortex.r0</source>
        <translation>poloměr jádra (km)</translation>
    </message>
    <message>
        <source>preset.vortex.cx</source>
        <translation>střed x (km)</translation>
    </message>
    <message>
        <source>preset.vortex.cy</source>
        <translation>střed y (km)</translation>
    </message>
    <message>
        <source>preset.jet.title</source>
        <translation>Sinusové proudění</translation>
    </message>
    <message>
        <source>preset.jet.formula</source>
        <translation>u = U·sin(π·y/L), v = 0 (pruhy proudění podél osy x)</translation>
    </message>
    <message>
        <source>preset.jet.U</source>
        <translation>největší rychlost větru (km/h)</translation>
    </message>
    <message>
        <source>preset.jet.L</source>
        <translation>poloviční vlnová délka (km)</translation>
    </message>
    <message>
        <source>scenario.depart-not-finite</source>
        <translation>čas odletu není číslo (musí být konečný)</translation>
    </message>
    <message>
        <source>scenario.depart-too-large</source>
        <translation>čas odletu je příliš daleko od 0 (nejvýše ±%1 h)</translation>
    </message>
    <message>
        <source>scenario.wind-not-stationary</source>
        <translation>vítr se mění s časem: tento výpočet je jen pro vítr, který se nemění („%1“ se s časem mění)</translation>
    </message>
    <message>
        <source>solver.not-certified-time-varying</source>
        <translation>vítr se mění s časem: optimalita této dráhy není ověřena (čelo extremál z A v čase odletu nebylo rozřešeno až do jejího času; mřížka v čase je kontrola, ne důkaz)</translation>
    </message>
    <message>
        <source>preset.tidal.title</source>
        <translation>Slapový proud (mění se s časem)</translation>
    </message>
    <message>
        <source>preset.tidal.formula</source>
        <translation>u = u0 + au·sin(2πt/P + φ), v = v0 + av·sin(2πt/P + φ) (všude stejný, kmitá v čase)</translation>
    </message>
    <message>
        <source>preset.tidal.u0</source>
        <translation>střední vítr ve směru +x (km/h)</translation>
    </message>
    <message>
        <source>preset.tidal.v0</source>
        <translation>střední vítr ve směru +y (km/h)</translation>
    </message>
    <message>
        <source>preset.tidal.au</source>
        <translation>amplituda ve směru +x (km/h)</translation>
    </message>
    <message>
        <source>preset.tidal.av</source>
        <translation>amplituda ve směru +y (km/h)</translation>
    </message>
    <message>
        <source>preset.tidal.period</source>
        <translation>perioda P (h)</translation>
    </message>
    <message>
        <source>preset.tidal.phase</source>
        <translation>fáze φ v čase t = 0 (rad)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.title</source>
        <translation>Unášený vír (mění se s časem)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.formula</source>
        <translation>w = k·(-(y - cy(t)), x - cx(t))·exp(-r²/r0²), střed (cx + vx·t, cy + vy·t)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.k</source>
        <translation>síla (1/h)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.r0</source>
        <translation>poloměr jádra (km)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.cx</source>
        <translation>střed x v čase t = 0 (km)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.cy</source>
        <translation>střed y v čase t = 0 (km)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.vx</source>
        <translation>rychlost středu ve směru +x (km/h)</translation>
    </message>
    <message>
        <source>preset.moving-vortex.vy</source>
        <translation>rychlost středu ve směru +y (km/h)</translation>
    </message>
    <message>
        <source>preset.double-gyre.title</source>
        <translation>Dvojitý vír (mění se s časem)</translation>
    </message>
    <message>
        <source>preset.double-gyre.formula</source>
        <translation>u = -πA·sin(πf)·cos(πy/L), v = πA·cos(πf)·sin(πy/L)·∂f/∂ξ, f = ε·sin(ωt)·ξ² + (1 - 2ε·sin(ωt))·ξ, ξ = x/L (dva protiběžné víry v [0, 2L] × [0, L])</translation>
    </message>
    <message>
        <source>preset.double-gyre.A</source>
        <translation>měřítko rychlosti: |w| až asi πA (km/h)</translation>
    </message>
    <message>
        <source>preset.double-gyre.eps</source>
        <translation>výkyv ε dělicí čáry vírů (část L)</translation>
    </message>
    <message>
        <source>preset.double-gyre.omega</source>
        <translation>úhlová frekvence ω výkyvu (1/h)</translation>
    </message>
    <message>
        <source>preset.double-gyre.L</source>
        <translation>délkové měřítko: víry vyplňují [0, 2L] × [0, L] (km)</translation>
    </message>
    <message>
        <source>method.closed-form</source>
        <translation>analytické řešení</translation>
    </message>
    <message>
        <source>method.shooting</source>
        <translation>metoda střelby</translation>
    </message>
</context>
<context>
    <name>zermelo::model::CsvExport</name>
    <message>
        <source>Could not write %1: %2</source>
        <translation>Nelze zapsat %1: %2</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>Nelze otevřít %1: %2</translation>
    </message>
    <message>
        <source>There is no optimal path to export.</source>
        <translation>Není žádná optimální trasa k exportu.</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>disk je plný</translation>
    </message>
</context>
<context>
    <name>zermelo::model::Experiments</name>
    <message>
        <source>Linear shear, V = 10 km/h, h = %1 km</source>
        <translation>Lineární střih větru, V = 10 km/h, h = %1 km</translation>
    </message>
    <message>
        <source>Starts on the x axis</source>
        <translation>Starty na ose x</translation>
    </message>
    <message>
        <source>The seed&apos;s linear shear u = -(V/h)·y with h = %1 km: six starts on the x axis, where the wind is calm</source>
        <translation>Lineární střih větru z článku, u = −(V/h)·y, h = %1 km: šest startů na ose x, kde je bezvětří</translation>
    </message>
    <message>
        <source>Starts on the y axis</source>
        <translation>Starty na ose y</translation>
    </message>
    <message>
        <source>The seed&apos;s linear shear with h = %1 km: six starts on the y axis, across the shear</source>
        <translation>Lineární střih větru z článku, h = %1 km: šest startů na ose y, napříč střihem</translation>
    </message>
    <message>
        <source>Starts in the four quadrants</source>
        <translation>Starty ve čtyřech kvadrantech</translation>
    </message>
    <message>
        <source>The seed&apos;s linear shear with h = %1 km: eight starts in the four quadrants</source>
        <translation>Lineární střih větru z článku, h = %1 km: osm startů ve čtyřech kvadrantech</translation>
    </message>
    <message>
        <source>h = %1 km: %2</source>
        <translation>h = %1 km: %2</translation>
    </message>
    <message>
        <source>Uniform wind faster than the airship (unreachable cone)</source>
        <translation>Stálý vítr rychlejší než vzducholoď (kužel nedosažitelnosti)</translation>
    </message>
    <message>
        <source>A uniform 15 km/h wind against V = 10 km/h: only starts inside the upwind cone can reach B, as the time-to-go map shows</source>
        <translation>Stálý vítr 15 km/h proti V = 10 km/h: B dosáhnou jen starty uvnitř kužele proti větru, jak ukazuje mapa zbývajícího času</translation>
    </message>
    <message>
        <source>More</source>
        <translation>Další</translation>
    </message>
    <message>
        <source>Smooth vortex</source>
        <translation>Hladký vír</translation>
    </message>
    <message>
        <source>A smooth vortex beside B: the extremals into B curl around its core</source>
        <translation>Hladký vír vedle B: extremály do B se stáčejí kolem jeho jádra</translation>
    </message>
    <message>
        <source>Sinusoidal jet</source>
        <translation>Sinusové proudění</translation>
    </message>
    <message>
        <source>A sinusoidal jet u = U·sin(π·y/L): the wavefronts stretch along the fast lanes</source>
        <translation>Sinusové proudění u = U·sin(π·y/L): vlnoplochy se protahují podél rychlých pruhů</translation>
    </message>
    <message>
        <source>Why seven extremals? The caustic and the cut locus</source>
        <translation>Proč sedm extremál? Kaustika a řezné místo</translation>
    </message>
    <message>
        <source>The smooth vortex: seven extremals join A to B; the caustic and the cut locus of the fan from A show why only one is the fastest (Help explains)</source>
        <translation>Hladký vír: A a B spojuje sedm extremál; kaustika a řezné místo vějíře z A ukazují, proč je nejrychlejší jen jedna (vysvětluje Nápověda)</translation>
    </message>
    <message>
        <source>the custom wind</source>
        <translation>vlastní vítr</translation>
    </message>
    <message>
        <source>The open scenario (%1) is still being solved.</source>
        <translation>Otevřený scénář (%1) se ještě řeší.</translation>
    </message>
    <message>
        <source>In the open scenario (%1) no extremal joins A to B, so there is nothing to compare.</source>
        <translation>V otevřeném scénáři (%1) nespojuje A a B žádná extremála, takže není co porovnávat.</translation>
    </message>
    <message>
        <source>In the open scenario (%1) one extremal joins A to B, and it is the fastest.</source>
        <translation>V otevřeném scénáři (%1) spojuje A a B jediná extremála a je nejrychlejší.</translation>
    </message>
    <message>
        <source>In the open scenario (%1) %2 extremals join A to B: globally optimal %3, locally optimal %4, not locally optimal %5.</source>
        <translation>V otevřeném scénáři (%1) spojuje A a B extremál: %2; globálně optimálních %3, lokálně optimálních %4, lokálně neoptimálních %5.</translation>
    </message>
    <message>
        <source>In this wind the fan from A never focuses: there are no conjugate points and no caustic, so every extremal through A and B is at least locally optimal.</source>
        <translation>V tomto větru se vějíř z A nikdy nesoustředí: nejsou tu konjugované body ani kaustika, takže každá extremála přes A a B je aspoň lokálně optimální.</translation>
    </message>
    <message>
        <source>Turn on the caustic and the cut locus and drag A: where B falls beyond them, more extremals appear.</source>
        <translation>Zapněte kaustiku a řezné místo a táhněte A: kde se B ocitne za nimi, objeví se další extremály.</translation>
    </message>
    <message>
        <source>Why several extremals, and why only one wins. Every extremal obeys Zermelo&apos;s equation, so each is a candidate; but an extremal is only optimal until two things can happen to it. First, its neighbours in the fan from A may cross it: where the fan focuses (a conjugate point, marked × on the other extremals), a slightly different heading reaches the same point in the same time, and past it the extremal is not even locally optimal. The conjugate points of the whole fan form the caustic; the wavefronts fold into swallowtails with their cusps on it. Second, an extremal that is still locally optimal may be beaten by a quite different one: the cut locus is where two optimal extremals from A arrive at the same time, and past it an extremal is no longer the fastest. Where B lies beyond the caustic or the cut locus, several extremals join A to B and all but one lose. Drag A and watch the extremals change their class as the caustic and the cut locus sweep past B.</source>
        <translation>Proč je extremál několik a proč vyhraje jen jedna. Každá extremála splňuje Zermelovu rovnici, a je tedy kandidátem; optimální však zůstává jen do chvíle, než se jí stane jedna ze dvou věcí. Zaprvé ji mohou protnout její sousedky z vějíře z A: kde se vějíř soustředí (konjugovaný bod, na ostatních extremálách označený ×), dosáhne stejného bodu ve stejném čase i trochu jiný směr letu a za tímto bodem už extremála není optimální ani lokálně. Konjugované body celého vějíře tvoří kaustiku; vlnoplochy se skládají do vlaštovčích ocasů s hroty na ní. Zadruhé může extremálu, která je stále lokálně optimální, porazit úplně jiná: řezné místo je tam, kam dvě optimální extremály z A doletí ve stejném čase, a za ním už extremála není nejrychlejší. Kde leží B za kaustikou nebo za řezným místem, spojuje A a B několik extremál a všechny kromě jedné prohrají. Táhněte A a sledujte, jak extremály mění svou třídu, když kaustika a řezné místo přejdou přes B.</translation>
    </message>
    <message>
        <source>The double gyre: ten minutes later, another route</source>
        <translation>Dvojitý vír: o deset minut později jiná trasa</translation>
    </message>
    <message>
        <source>A wind that changes with time: leaving A at 4:40 the fastest way up to B goes round through the left gyre; set the departure to 4:50 and it goes through the right one</source>
        <translation>Vítr, který se mění s časem: při odletu z A ve 4:40 vede nejrychlejší cesta vzhůru do B oklikou levým vírem; nastavte odlet na 4:50 a povede pravým</translation>
    </message>
    <message>
        <source>Sea breeze: a wind from a data file</source>
        <translation>Mořský vánek: vítr ze souboru s daty</translation>
    </message>
    <message>
        <source>A wind read from a data file: in the afternoon the sea breeze blows onshore across the coast at x = 0, and flying back out to sea against it takes almost twice as long as in calm air</source>
        <translation>Vítr načtený ze souboru s daty: odpoledne vane mořský vánek přes pobřeží u x = 0 na pevninu a let proti němu zpět na moře trvá skoro dvakrát déle než v bezvětří</translation>
    </message>
    <message>
        <source>the wind from %1</source>
        <translation>vítr ze souboru %1</translation>
    </message>
</context>
<context>
    <name>zermelo::model::HandoutText</name>
    <message>
        <source>%1 and %2</source>
        <translation>%1 a %2</translation>
    </message>
    <message>
        <source>The thick line is the optimal path, T = %1 h; its arrows show the heading β.</source>
        <translation>Silná čára je optimální trasa, T = %1 h; její šipky ukazují směr letu β.</translation>
    </message>
    <message>
        <source>No optimal path is drawn: none was found (see the results).</source>
        <translation>Optimální trasa není nakreslena: žádná nebyla nalezena (viz výsledky).</translation>
    </message>
    <message>
        <source>The dashed lines, labelled with their times, are the other extremals through A and B.</source>
        <translation>Čárkované čáry popsané svými časy jsou další extremály přes A a B.</translation>
    </message>
    <message>
        <source>A × marks a conjugate point: past it an extremal is no longer even locally optimal.</source>
        <translation>Znak × označuje konjugovaný bod: za ním už extremála není optimální ani lokálně.</translation>
    </message>
    <message>
        <source>The thinner lines are the optimal paths from the other starts.</source>
        <translation>Tenčí čáry jsou optimální trasy z dalších startů.</translation>
    </message>
    <message>
        <source>A red × marks another start from which no path to B was found.</source>
        <translation>Červený znak × označuje další start, z něhož nebyla nalezena žádná trasa do B.</translation>
    </message>
    <message>
        <source>For comparison, the baselines: pursuit (always heading for B) and the straight ground track.</source>
        <translation>Pro srovnání naivní strategie: stíhací křivka (míří stále na B) a přímá trať.</translation>
    </message>
    <message>
        <source>For comparison, the baseline pursuit (always heading for B).</source>
        <translation>Pro srovnání naivní strategie: stíhací křivka (míří stále na B).</translation>
    </message>
    <message>
        <source>For comparison, the baseline straight ground track.</source>
        <translation>Pro srovnání naivní strategie: přímá trať.</translation>
    </message>
    <message>
        <source>The small arrows show the wind w(x, y); the key gives their scale.</source>
        <translation>Malé šipky ukazují vítr w(x, y); jejich měřítko udává vzorová šipka.</translation>
    </message>
    <message>
        <source>The hatched area is where the wind is faster than the airship (|w| &gt; V): there it cannot hold its place.</source>
        <translation>Vyšrafovaná oblast je tam, kde je vítr rychlejší než vzducholoď (|w| &gt; V): tam se vzducholoď neudrží na místě.</translation>
    </message>
    <message>
        <source>The colours show the wind speed |w| in km/h, on the scale beside the plane.</source>
        <translation>Barvy ukazují rychlost větru |w| v km/h podle stupnice vedle roviny.</translation>
    </message>
    <message>
        <source>The colours show the least time to go to B in h, on the scale beside the plane; the isochrones join the points of equal time to go.</source>
        <translation>Barvy ukazují nejkratší zbývající čas do B v h podle stupnice vedle roviny; izochrony spojují body se stejným zbývajícím časem.</translation>
    </message>
    <message>
        <source>The thin lines into B are the extremals that arrive at B from every direction.</source>
        <translation>Tenké čáry do B jsou extremály, které přilétají do B ze všech směrů.</translation>
    </message>
    <message>
        <source>The thin lines from A are the fan of extremals leaving A in every direction.</source>
        <translation>Tenké čáry z A jsou vějíř extremál, které vylétají z A všemi směry.</translation>
    </message>
    <message>
        <source>The wavefronts show how far the airship gets from A in %1 h.</source>
        <translation>Vlnoplochy ukazují, kam až se vzducholoď z A dostane za %1 h.</translation>
    </message>
    <message>
        <source>The dotted extremals and fronts go round the no-fly zones: they leave a zone&apos;s boundary where an extremal grazes it, flying along it first.</source>
        <translation>Tečkované extremály a vlnoplochy obtékají bezletové zóny: opouštějí hranici zóny tam, kde se jí extremála dotkne, a nejprve letí podél ní.</translation>
    </message>
    <message>
        <source>The caustic is where neighbouring extremals from A focus (their conjugate points).</source>
        <translation>Kaustika je místo, kde se sousední extremály z A soustředí (jejich konjugované body).</translation>
    </message>
    <message>
        <source>The cut locus is where two optimal paths from A arrive at the same time.</source>
        <translation>Řezné místo je tam, kam dvě optimální cesty z A doletí ve stejném čase.</translation>
    </message>
    <message>
        <source>The corridor&apos;s contours: a path made to pass through them takes %1 % longer than the optimum.</source>
        <translation>Vrstevnice koridoru: cesta vedená přes ně trvá o %1 % déle než optimum.</translation>
    </message>
    <message>
        <source>u(x, y) = %1, v(x, y) = %2 (km/h)</source>
        <translation>u(x, y) = %1, v(x, y) = %2 (km/h)</translation>
    </message>
    <message>
        <source>Custom wind</source>
        <translation>Vlastní vítr</translation>
    </message>
    <message>
        <source>The start A is at the target B: there is nothing to fly, so there is no path, time or heading.</source>
        <translation>Start A leží v cíli B: není kam letět, a proto tu není žádná trasa, čas ani směr letu.</translation>
    </message>
    <message>
        <source>B cannot be reached from A: no flight of the airship gets there.</source>
        <translation>Z A nelze do B doletět: žádný let vzducholodi tam nevede.</translation>
    </message>
    <message>
        <source>B cannot be reached from A: %1.</source>
        <translation>Z A nelze do B doletět: %1.</translation>
    </message>
    <message>
        <source>This scenario cannot be solved.</source>
        <translation>Tento scénář nelze vyřešit.</translation>
    </message>
    <message>
        <source>This scenario cannot be solved: %1.</source>
        <translation>Tento scénář nelze vyřešit: %1.</translation>
    </message>
    <message>
        <source>No path from A to B was found.</source>
        <translation>Žádná trasa z A do B nebyla nalezena.</translation>
    </message>
    <message>
        <source>No path from A to B was found: %1.</source>
        <translation>Žádná trasa z A do B nebyla nalezena: %1.</translation>
    </message>
    <message>
        <source>Positions in km, to one scale on both axes; A is the start, B the target.</source>
        <translation>Polohy v km, v obou osách ve stejném měřítku; A je start, B cíl.</translation>
    </message>
    <message>
        <source>d MMMM yyyy</source>
        <translation>d. MMMM yyyy</translation>
    </message>
    <message>
        <source>Wind</source>
        <translation>Vítr</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Scénář</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Výsledky</translation>
    </message>
    <message>
        <source>What the figure shows</source>
        <translation>Co ukazuje obrázek</translation>
    </message>
    <message>
        <source>Heading β and ground speed along the optimal path</source>
        <translation>Směr letu β a rychlost vůči zemi na optimální trase</translation>
    </message>
    <message>
        <source>The colours show the least time from A in h, leaving A at %1, on the scale beside the plane; the isochrones join the points the airship can reach at the same time.</source>
        <translation>Barvy ukazují nejkratší čas od A v h při odletu z A v %1 podle stupnice vedle roviny; izochrony spojují body, kam vzducholoď může doletět ve stejný čas.</translation>
    </message>
    <message>
        <source>The thin lines into B are the extremals that arrive at B from every direction at %1, when the optimal path does.</source>
        <translation>Tenké čáry do B jsou extremály, které přilétají do B ze všech směrů v %1, současně s optimální cestou.</translation>
    </message>
    <message>
        <source>The thin lines from A are the fan of extremals leaving A in every direction at %1.</source>
        <translation>Tenké čáry z A jsou vějíř extremál, které vylétají z A všemi směry v %1.</translation>
    </message>
    <message>
        <source>The wavefronts show how far the airship gets from A in %1 h, leaving at %2.</source>
        <translation>Vlnoplochy ukazují, kam až se vzducholoď z A dostane za %1 h při odletu v %2.</translation>
    </message>
</context>
<context>
    <name>zermelo::model::PlaneGeometry</name>
    <message>
        <source>A cannot reach B: the wind is too strong.
%1</source>
        <translation>Z A nelze doletět do B: vítr je příliš silný.
%1</translation>
    </message>
    <message>
        <source>No extremal from A reaches B.
%1</source>
        <translation>Žádná extremála z A nedosáhne B.
%1</translation>
    </message>
    <message>
        <source>Invalid scenario: %1</source>
        <translation>Neplatný scénář: %1</translation>
    </message>
    <message>
        <source>The integration failed: %1</source>
        <translation>Integrace selhala: %1</translation>
    </message>
    <message>
        <source>%1 h</source>
        <translation>%1 h</translation>
    </message>
    <message>
        <source>T = %1</source>
        <translation>T = %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: never arrives</source>
        <translation>%1: nedoletí</translation>
    </message>
    <message>
        <source>t = %1</source>
        <translation>t = %1</translation>
    </message>
    <message>
        <source>caustic</source>
        <translation>kaustika</translation>
    </message>
    <message>
        <source>cut locus</source>
        <translation>řezné místo</translation>
    </message>
    <message>
        <source>+%1 %</source>
        <translation>+%1 %</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>Invalid wind field: %1</source>
        <translation>Neplatné větrné pole: %1</translation>
    </message>
    <message>
        <source>An overlay could not be computed: %1</source>
        <translation>Vrstvu nelze spočítat: %1</translation>
    </message>
</context>
<context>
    <name>zermelo::model::ResultText</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>(%1, %2) km</source>
        <translation>(%1; %2) km</translation>
    </message>
    <message>
        <source>%1 h = %2 min</source>
        <translation>%1 h = %2 min</translation>
    </message>
    <message>
        <source>solving…</source>
        <translation>řeší se…</translation>
    </message>
    <message>
        <source>optimal path found (%1)</source>
        <translation>optimální trasa nalezena (%1)</translation>
    </message>
    <message>
        <source>unreachable</source>
        <translation>nedosažitelné</translation>
    </message>
    <message>
        <source>no extremal found</source>
        <translation>extremála nenalezena</translation>
    </message>
    <message>
        <source>integration failed</source>
        <translation>integrace selhala</translation>
    </message>
    <message>
        <source>invalid input</source>
        <translation>neplatný vstup</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>zrušeno</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>počítá se…</translation>
    </message>
    <message>
        <source>not flown</source>
        <translation>nepočítáno</translation>
    </message>
    <message>
        <source>never arrives: %1</source>
        <translation>nedoletí: %1</translation>
    </message>
    <message>
        <source>; the optimum saves %1 %</source>
        <translation>; optimum ušetří %1 %</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Pole</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>%1 km/h</source>
        <translation>%1 km/h</translation>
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
        <source>Status</source>
        <translation>Stav</translation>
    </message>
    <message>
        <source>T</source>
        <translation>T</translation>
    </message>
    <message>
        <source>β_A</source>
        <translation>β_A</translation>
    </message>
    <message>
        <source>β_B</source>
        <translation>β_B</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Proč</translation>
    </message>
    <message>
        <source>Extremals</source>
        <translation>Extremály</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Pursuit</source>
        <translation>Stíhací křivka</translation>
    </message>
    <message>
        <source>Straight track</source>
        <translation>Přímá trať</translation>
    </message>
    <message>
        <source>Other starts</source>
        <translation>Další starty</translation>
    </message>
    <message>
        <source>%1 of %2 solved</source>
        <translation>vyřešeno %1 z %2</translation>
    </message>
    <message>
        <source>Custom wind</source>
        <translation>Vlastní vítr</translation>
    </message>
    <message>
        <source>globally optimal</source>
        <translation>globálně optimální</translation>
    </message>
    <message>
        <source>locally optimal</source>
        <translation>lokálně optimální</translation>
    </message>
    <message>
        <source>not locally optimal: conjugate point at t = %1 h</source>
        <translation>není lokálně optimální: konjugovaný bod v t = %1 h</translation>
    </message>
    <message>
        <source>not locally optimal</source>
        <translation>není lokálně optimální</translation>
    </message>
    <message>
        <source>not classified</source>
        <translation>nezařazena</translation>
    </message>
    <message>
        <source>Exact: every extremal is known in closed form</source>
        <translation>Přesně: každá extremála je známa analyticky</translation>
    </message>
    <message>
        <source>Certified: no faster path round the zones (the fans of %1 extremals from A, the corners and the boundaries are complete up to %2 h)</source>
        <translation>Ověřeno: rychlejší cesta kolem zón není (vějíře %1 extremál z A, rohů a okrajů jsou úplné až do %2 h)</translation>
    </message>
    <message>
        <source>Certified: no faster path (the front of %1 extremals from A is complete up to %2 h)</source>
        <translation>Ověřeno: rychlejší cesta není (čelo %1 extremál z A je úplné až do %2 h)</translation>
    </message>
    <message>
        <source>Optimal within %1 % (no path arrives before %2 h)</source>
        <translation>Optimální s přesností %1 % (žádná cesta nepřiletí dřív než za %2 h)</translation>
    </message>
    <message>
        <source>; a grid solution agrees: %1 h, %2 % above</source>
        <translation>; řešení na mřížce souhlasí: %1 h, o %2 % víc</translation>
    </message>
    <message>
        <source>; a grid solution takes %1 h, %2 % above</source>
        <translation>; řešení na mřížce trvá %1 h, o %2 % víc</translation>
    </message>
    <message>
        <source>Not certified: the grid solution finds no way to B either</source>
        <translation>Neověřeno: ani řešení na mřížce nenachází cestu do B</translation>
    </message>
    <message>
        <source>; the grid solution finds no way to B</source>
        <translation>; řešení na mřížce cestu do B nenachází</translation>
    </message>
    <message>
        <source> (the search reached its time limit)</source>
        <translation> (hledání dosáhlo časového limitu)</translation>
    </message>
    <message>
        <source> (the search reached its work budget)</source>
        <translation> (hledání vyčerpalo svůj rozpočet práce)</translation>
    </message>
    <message>
        <source>Not certified</source>
        <translation>Neověřeno</translation>
    </message>
    <message>
        <source>Global check</source>
        <translation>Globální kontrola</translation>
    </message>
    <message>
        <source>  %1.</source>
        <translation>  %1.</translation>
    </message>
    <message>
        <source>%1 h, β_A = %2, %3</source>
        <translation>%1 h, β_A = %2, %3</translation>
    </message>
    <message>
        <source>%1 h (%2)</source>
        <translation>%1 h (%2)</translation>
    </message>
    <message>
        <source>Departure</source>
        <translation>Odlet</translation>
    </message>
    <message>
        <source>t = %1 on the wind&apos;s clock</source>
        <translation>t = %1 na hodinách větru</translation>
    </message>
    <message>
        <source>Arrival</source>
        <translation>Přílet</translation>
    </message>
    <message>
        <source>Wind from file: %1</source>
        <translation>Vítr ze souboru: %1</translation>
    </message>
    <message>
        <source>Wind data</source>
        <translation>Data větru</translation>
    </message>
    <message>
        <source>A faster route leaves the wind data at (%1, %2) km: this one stays inside</source>
        <translation>Rychlejší trasa opouští data větru v bodě (%1; %2) km: tato zůstává uvnitř</translation>
    </message>
</context>
<context>
    <name>zermelo::model::ScenarioDocument</name>
    <message>
        <source>Move A</source>
        <translation>Posunout A</translation>
    </message>
    <message>
        <source>Move B</source>
        <translation>Posunout B</translation>
    </message>
    <message>
        <source>Change airspeed</source>
        <translation>Změnit vlastní rychlost</translation>
    </message>
    <message>
        <source>Change wind field</source>
        <translation>Změnit větrné pole</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>Změnit %1</translation>
    </message>
    <message>
        <source>Edit custom wind</source>
        <translation>Upravit vlastní vítr</translation>
    </message>
    <message>
        <source>Custom wind</source>
        <translation>Vlastní vítr</translation>
    </message>
    <message>
        <source>Change overlays</source>
        <translation>Změnit zobrazení</translation>
    </message>
    <message>
        <source>Change wavefront times</source>
        <translation>Změnit časy vlnoploch</translation>
    </message>
    <message>
        <source>Change departure</source>
        <translation>Změnit čas odletu</translation>
    </message>
    <message>
        <source>Open wind file</source>
        <translation>Otevřít soubor s větrem</translation>
    </message>
</context>
<context>
    <name>zermelo::model::ScenarioFile</name>
    <message>
        <source>%1: cannot read the file: %2</source>
        <translation>%1: soubor nelze přečíst: %2</translation>
    </message>
    <message>
        <source>%1: the file is too large to be a scenario (%2 bytes)</source>
        <translation>%1: soubor je na scénář příliš velký (%2 bajtů)</translation>
    </message>
    <message>
        <source>%1: not valid JSON at offset %2 (line %3, column %4): %5</source>
        <translation>%1: neplatný JSON na pozici %2 (řádek %3, sloupec %4): %5</translation>
    </message>
    <message>
        <source>%1: expected a JSON object {&quot;version&quot;: 1, &quot;field&quot;: …}, got %2</source>
        <translation>%1: očekává se objekt JSON {&quot;version&quot;: 1, &quot;field&quot;: …}, zadáno %2</translation>
    </message>
    <message>
        <source>a list</source>
        <translation>seznam</translation>
    </message>
    <message>
        <source>a single value</source>
        <translation>jediná hodnota</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: cannot write the file: %2</source>
        <translation>%1: soubor nelze zapsat: %2</translation>
    </message>
</context>
<context>
    <name>zermelo::model::ScenarioState</name>
    <message>
        <source>nothing (the key is missing)</source>
        <translation>nic (klíč chybí)</translation>
    </message>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>the string &quot;%1&quot;</source>
        <translation>řetězec „%1“</translation>
    </message>
    <message numerus="yes">
        <source>a list of %n value(s)</source>
        <translation>
            <numerusform>seznam s %n hodnotou</numerusform>
            <numerusform>seznam s %n hodnotami</numerusform>
            <numerusform>seznam s %n hodnotami</numerusform>
        </translation>
    </message>
    <message>
        <source>an object</source>
        <translation>objekt</translation>
    </message>
    <message>
        <source>key &quot;%1&quot;: expected %2, got %3</source>
        <translation>klíč „%1“: očekává se %2, zadáno %3</translation>
    </message>
    <message>
        <source>{&quot;circle&quot;: {&quot;center&quot;: [x, y], &quot;radius&quot;: r}} or {&quot;polygon&quot;: [[x, y], …]}</source>
        <translation>{&quot;circle&quot;: {&quot;center&quot;: [x, y], &quot;radius&quot;: r}} nebo {&quot;polygon&quot;: [[x, y], …]}</translation>
    </message>
    <message>
        <source>{&quot;center&quot;: [x, y], &quot;radius&quot;: r} in km</source>
        <translation>{&quot;center&quot;: [x, y], &quot;radius&quot;: r} v km</translation>
    </message>
    <message>
        <source>the radius r in km</source>
        <translation>poloměr r v km</translation>
    </message>
    <message>
        <source>a list of at least 3 corners [x, y] in km</source>
        <translation>seznam nejméně 3 vrcholů [x, y] v km</translation>
    </message>
    <message>
        <source>a list of no-fly zones</source>
        <translation>seznam bezletových zón</translation>
    </message>
    <message>
        <source>the name of a wind field</source>
        <translation>název větrného pole</translation>
    </message>
    <message>
        <source>key &quot;field&quot;: unknown field &quot;%1&quot; (known: %2)</source>
        <translation>klíč „field“: neznámé pole „%1“ (známá: %2)</translation>
    </message>
    <message>
        <source>an object of numbers</source>
        <translation>objekt s čísly</translation>
    </message>
    <message>
        <source>key &quot;%1&quot;: expected a number, got %2</source>
        <translation>klíč „%1“: očekává se číslo, zadáno %2</translation>
    </message>
    <message>
        <source>key &quot;%1&quot;: %2</source>
        <translation>klíč „%1“: %2</translation>
    </message>
    <message>
        <source>the airspeed V in km/h</source>
        <translation>vlastní rychlost V v km/h</translation>
    </message>
    <message>
        <source>[x, y] in km with |x|, |y| ≤ %1</source>
        <translation>[x, y] v km, kde |x|, |y| ≤ %1</translation>
    </message>
    <message>
        <source>a list of [x, y]</source>
        <translation>seznam [x, y]</translation>
    </message>
    <message>
        <source>an object of true/false switches</source>
        <translation>objekt s přepínači true/false</translation>
    </message>
    <message>
        <source>the path of the wind&apos;s data file for the field &quot;wind-file&quot;</source>
        <translation>cestu k datovému souboru větru pro pole „wind-file“</translation>
    </message>
    <message>
        <source>a wind from a data file takes no parameters</source>
        <translation>vítr z datového souboru nemá žádné parametry</translation>
    </message>
    <message>
        <source>key &quot;overlays.%1&quot;: unknown overlay</source>
        <translation>klíč „overlays.%1“: neznámá vrstva</translation>
    </message>
    <message>
        <source>key &quot;overlays.%1&quot;: expected true or false, got %2</source>
        <translation>klíč „overlays.%1“: očekává se true nebo false, zadáno %2</translation>
    </message>
    <message>
        <source>a list of positive times in h</source>
        <translation>seznam kladných časů v h</translation>
    </message>
    <message>
        <source>key &quot;wavefrontTimes[%1]&quot;: expected a positive time in h, got %2</source>
        <translation>klíč „wavefrontTimes[%1]“: očekává se kladný čas v h, zadáno %2</translation>
    </message>
    <message>
        <source>[xMin, xMax, yMin, yMax] in km with min &lt; max</source>
        <translation>[xMin, xMax, yMin, yMax] v km, kde min &lt; max</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>řetězec</translation>
    </message>
    <message>
        <source>key &quot;expressions&quot;: expected {&quot;u&quot;: &quot;…&quot;, &quot;v&quot;: &quot;…&quot;} for the field &quot;expr&quot;</source>
        <translation>klíč „expressions“: pro pole „expr“ se očekává {&quot;u&quot;: &quot;…&quot;, &quot;v&quot;: &quot;…&quot;}</translation>
    </message>
    <message>
        <source>key &quot;expressions.%1&quot;: expected a string</source>
        <translation>klíč „expressions.%1“: očekává se řetězec</translation>
    </message>
    <message>
        <source>the airspeed V must be positive and at most %1 km/h, got %2</source>
        <translation>vlastní rychlost V musí být kladná a nejvýše %1 km/h, zadáno %2</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <translation>očekává se %1, zadáno %2</translation>
    </message>
    <message>
        <source>position %1: %2</source>
        <translation>pozice %1: %2</translation>
    </message>
</context>
<context>
    <name>zermelo::model::Settings</name>
    <message>
        <source>The settings file %1 cannot be read: the defaults are used and the file is left as it is.</source>
        <translation>Soubor nastavení %1 nelze přečíst: použije se výchozí nastavení a soubor zůstane beze změny.</translation>
    </message>
    <message>
        <source>The settings file %1 is corrupt: the defaults are used and the file is left as it is.</source>
        <translation>Soubor nastavení %1 je poškozený: použije se výchozí nastavení a soubor zůstane beze změny.</translation>
    </message>
    <message>
        <source>The settings cannot be saved to %1 (the folder is read-only): changes last until the program ends.</source>
        <translation>Nastavení nelze uložit do %1 (složka je jen pro čtení): změny platí jen do ukončení programu.</translation>
    </message>
</context>
<context>
    <name>zermelo::model::ZoneText</name>
    <message>
        <source>No-fly zone %1 (circle, centre (%2, %3) km, radius %4 km)</source>
        <translation>Bezletová zóna %1 (kruh, střed (%2; %3) km, poloměr %4 km)</translation>
    </message>
    <message>
        <source>No-fly zone %1 (polygon, %2 corners)</source>
        <translation>Bezletová zóna %1 (mnohoúhelník, počet vrcholů: %2)</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::AboutDialog</name>
    <message>
        <source>Version %1</source>
        <translation>Verze %1</translation>
    </message>
    <message>
        <source>Drag A and B, change the wind and the airspeed, and compare the optimal path with the naive strategies.</source>
        <translation>Přetahujte body A a B, měňte vítr a vlastní rychlost a porovnejte optimální trasu s naivními strategiemi.</translation>
    </message>
    <message>
        <source>It grew out of the student paper %1 by O.&amp;nbsp;Kureš, M.&amp;nbsp;Mikloš and L.&amp;nbsp;Trnka.</source>
        <translation>Program vznikl ze studentské práce %1 autorů O.&amp;nbsp;Kureše, M.&amp;nbsp;Mikloše a&amp;nbsp;L.&amp;nbsp;Trnky.</translation>
    </message>
    <message>
        <source>Built with:</source>
        <translation>Využívá knihovny:</translation>
    </message>
    <message>
        <source>Copyright © 2026 the Zermelo Navigator authors. Free software under the MIT licence.</source>
        <translation>Copyright © 2026 autoři programu Zermelo Navigator. Svobodný software šířený pod licencí MIT.</translation>
    </message>
    <message>
        <source>About Zermelo Navigator</source>
        <translation>O programu Zermelo Navigator</translation>
    </message>
    <message>
        <source>Time-optimal navigation of an airship in a wind field, steady or changing with time (Zermelo&apos;s problem).</source>
        <translation>Časově optimální navigace vzducholodi ve větrném poli, stálém nebo měnícím se s časem (Zermelova úloha).</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::AnimationController</name>
    <message>
        <source>Animation</source>
        <translation>Animace</translation>
    </message>
    <message>
        <source>Fly</source>
        <translation>Letět</translation>
    </message>
    <message>
        <source>Fly the airship along the optimal path (Space)</source>
        <translation>Provést vzducholoď po optimální trase (mezerník)</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Zastavit</translation>
    </message>
    <message>
        <source>Stop and hide the airship</source>
        <translation>Zastavit a skrýt vzducholoď</translation>
    </message>
    <message>
        <source>Scrub along the optimal flight</source>
        <translation>Posun po optimálním letu</translation>
    </message>
    <message>
        <source>t = %1 h of %2 h</source>
        <translation>t = %1 h z %2 h</translation>
    </message>
    <message>
        <source>T = %1 h</source>
        <translation>T = %1 h</translation>
    </message>
    <message>
        <source>There is no optimal path to fly.</source>
        <translation>Není žádná optimální trasa, po které letět.</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::ControlPanel</name>
    <message>
        <source>Wind field</source>
        <translation>Větrné pole</translation>
    </message>
    <message>
        <source>Custom: u(x, y), v(x, y)</source>
        <translation>Vlastní: u(x, y), v(x, y)</translation>
    </message>
    <message>
        <source>The eastward wind u(x, y) in km/h, with x and y in km</source>
        <translation>Složka větru u(x, y) k východu v km/h, x a y v km</translation>
    </message>
    <message>
        <source>The northward wind v(x, y) in km/h, with x and y in km</source>
        <translation>Složka větru v(x, y) k severu v km/h, x a y v km</translation>
    </message>
    <message>
        <source>e.g. k = 8, r0 = 1</source>
        <translation>např. k = 8, r0 = 1</translation>
    </message>
    <message>
        <source>Named constants for the expressions: name = value, separated by commas</source>
        <translation>Pojmenované konstanty pro výrazy: název = hodnota, oddělené čárkami</translation>
    </message>
    <message>
        <source>x, y in km, wind in km/h; pi, e, + − * / ^, sin, cos, exp, log, sqrt, abs, atan2(y, x), hypot(a, b), min, max, c ? a : b</source>
        <translation>x, y v km, vítr v km/h; pi, e, + − * / ^, sin, cos, exp, log, sqrt, abs, atan2(y, x), hypot(a, b), min, max, c ? a : b</translation>
    </message>
    <message>
        <source>u =</source>
        <translation>u =</translation>
    </message>
    <message>
        <source>v =</source>
        <translation>v =</translation>
    </message>
    <message>
        <source>with</source>
        <translation>kde</translation>
    </message>
    <message>
        <source>Airship and points</source>
        <translation>Vzducholoď a body</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source>Airspeed V: the airship&apos;s speed relative to the air (km/h)</source>
        <translation>Vlastní rychlost V: rychlost vzducholodi vůči vzduchu (km/h)</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>Start A, x (km)</source>
        <translation>Start A, souřadnice x (km)</translation>
    </message>
    <message>
        <source>Start A, y (km)</source>
        <translation>Start A, souřadnice y (km)</translation>
    </message>
    <message>
        <source>Target B, x (km)</source>
        <translation>Cíl B, souřadnice x (km)</translation>
    </message>
    <message>
        <source>Target B, y (km)</source>
        <translation>Cíl B, souřadnice y (km)</translation>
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
        <source>Show</source>
        <translation>Zobrazit</translation>
    </message>
    <message>
        <source>Wind arrows</source>
        <translation>Šipky větru</translation>
    </message>
    <message>
        <source>The wind as a quiver of arrows</source>
        <translation>Vítr jako pole šipek</translation>
    </message>
    <message>
        <source>Wind speed map</source>
        <translation>Mapa rychlosti větru</translation>
    </message>
    <message>
        <source>Colour map of the wind speed |w|</source>
        <translation>Barevná mapa rychlosti větru |w|</translation>
    </message>
    <message>
        <source>|w| &gt; V region</source>
        <translation>Oblast |w| &gt; V</translation>
    </message>
    <message>
        <source>Hatch the region where the wind is faster than the airship</source>
        <translation>Vyšrafovat oblast, kde je vítr rychlejší než vzducholoď</translation>
    </message>
    <message>
        <source>Other extremals</source>
        <translation>Další extremály</translation>
    </message>
    <message>
        <source>Extremals through A and B that are not the fastest</source>
        <translation>Extremály procházející A a B, které nejsou nejrychlejší</translation>
    </message>
    <message>
        <source>Extremals into B</source>
        <translation>Extremály do B</translation>
    </message>
    <message>
        <source>The backward family of extremals ending at B</source>
        <translation>Zpětná rodina extremál končících v B</translation>
    </message>
    <message>
        <source>Extremals from A</source>
        <translation>Extremály z A</translation>
    </message>
    <message>
        <source>The forward fan of extremals starting at A</source>
        <translation>Vějíř extremál vycházejících z A</translation>
    </message>
    <message>
        <source>Wavefronts</source>
        <translation>Vlnoplochy</translation>
    </message>
    <message>
        <source>Points reachable from A at the chosen times (fronts of the forward fan)</source>
        <translation>Body dosažitelné z A ve zvolených časech (čela vějíře extremál)</translation>
    </message>
    <message>
        <source>Time-to-go map</source>
        <translation>Mapa zbývajícího času</translation>
    </message>
    <message>
        <source>The least time to B from every point, with isochrones (computed in the background)</source>
        <translation>Nejkratší čas letu do B z každého bodu, s izochronami (počítá se na pozadí)</translation>
    </message>
    <message>
        <source>Baselines</source>
        <translation>Srovnávací strategie</translation>
    </message>
    <message>
        <source>Pursuit (always point at B) and straight ground track</source>
        <translation>Stíhací křivka (míří stále na B) a přímá trať</translation>
    </message>
    <message>
        <source>Wavefront times</source>
        <translation>Časy vlnoploch</translation>
    </message>
    <message>
        <source>auto: T/4, T/2, 3T/4, T</source>
        <translation>výchozí T/4, T/2, 3T/4, T</translation>
    </message>
    <message>
        <source>Times in hours, separated by commas; empty for quarters of the optimal time</source>
        <translation>Časy v hodinách oddělené čárkami; prázdné pole znamená čtvrtiny optimálního času</translation>
    </message>
    <message>
        <source>h</source>
        <translation>h</translation>
    </message>
    <message>
        <source>Enter positive times in hours, e.g. 0.05, 0.1, 0.2</source>
        <translation>Zadejte kladné časy v hodinách, např. 0.05, 0.1, 0.2</translation>
    </message>
    <message>
        <source>The last valid wind stays in effect.</source>
        <translation>Platí dál poslední správně zadaný vítr.</translation>
    </message>
    <message>
        <source>parameters, position %1: %2</source>
        <translation>parametry, pozice %1: %2</translation>
    </message>
    <message>
        <source>%1, position %2: %3</source>
        <translation>%1, pozice %2: %3</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>parameters: %1</source>
        <translation>parametry: %1</translation>
    </message>
    <message>
        <source>Caustic</source>
        <translation>Kaustika</translation>
    </message>
    <message>
        <source>Where neighbouring extremals from A focus (their conjugate points): past it an extremal is no longer even locally optimal</source>
        <translation>Kde se sousední extremály z A soustředí (jejich konjugované body): za ní už extremála není optimální ani lokálně</translation>
    </message>
    <message>
        <source>Cut locus</source>
        <translation>Řezné místo</translation>
    </message>
    <message>
        <source>Where two optimal paths from A meet in the same time: past it an extremal is no longer the fastest</source>
        <translation>Kde se dvě optimální cesty z A potkají ve stejném čase: za ním už extremála není nejrychlejší</translation>
    </message>
    <message>
        <source>Near-optimal corridor</source>
        <translation>Téměř optimální koridor</translation>
    </message>
    <message>
        <source>The extra time of the best path from A to B through each point, with contours at 1 %, 5 % and 10 % of the optimal time (computed in the background)</source>
        <translation>Časová ztráta nejlepší cesty z A do B přes každý bod, s vrstevnicemi 1 %, 5 % a 10 % optimálního času (počítá se na pozadí)</translation>
    </message>
    <message>
        <source>%1; paths through there cannot be flown.</source>
        <translation>%1; tudy se letět nedá.</translation>
    </message>
    <message>
        <source> h</source>
        <translation> h</translation>
    </message>
    <message>
        <source>Departure from A on the wind&apos;s clock, hours:minutes (type 1:30 or 1.5); the arrows step by ten minutes. It matters for a wind that changes with time.</source>
        <translation>Odlet z A na hodinách větru, hodiny:minuty (zadejte 1:30 nebo 1,5); šipky krokují po deseti minutách. Záleží na něm u větru, který se mění s časem.</translation>
    </message>
    <message>
        <source>Departure time</source>
        <translation>Čas odletu</translation>
    </message>
    <message>
        <source>The time the airship leaves A on the wind&apos;s clock, in hours and minutes</source>
        <translation>Čas, kdy vzducholoď opouští A, na hodinách větru, v hodinách a minutách</translation>
    </message>
    <message>
        <source>Departure</source>
        <translation>Odlet</translation>
    </message>
    <message>
        <source>The wind drawn (arrows, |w| map, |w| &gt; V region) at a time between the departure and the arrival; in Fly it follows the airship&apos;s clock</source>
        <translation>Vítr kreslený (šipky, mapa |w|, oblast |w| &gt; V) v čase mezi odletem a příletem; při letu sleduje hodiny vzducholodi</translation>
    </message>
    <message>
        <source>Wind time</source>
        <translation>Čas větru</translation>
    </message>
    <message>
        <source>The time after the departure at which the wind is drawn</source>
        <translation>Čas od odletu, ve kterém je vítr nakreslen</translation>
    </message>
    <message>
        <source>Wind at %1 h (%2 after the departure)</source>
        <translation>Vítr v čase %1 h (%2 po odletu)</translation>
    </message>
    <message>
        <source>%1: %2 × %3 nodes</source>
        <translation>%1: %2 × %3 uzlů</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>ustálený</translation>
    </message>
    <message>
        <source>Wind from file: %1</source>
        <translation>Vítr ze souboru: %1</translation>
    </message>
    <message>
        <source>layers: %1, from %2 to %3</source>
        <translation>vrstvy: %1, od %2 do %3</translation>
    </message>
    <message>
        <source>Longitude and latitude on a local plane about %1</source>
        <translation>Zeměpisná délka a šířka na místní rovině kolem %1</translation>
    </message>
    <message>
        <source>Longitude and latitude on a local plane</source>
        <translation>Zeměpisná délka a šířka na místní rovině</translation>
    </message>
    <message>
        <source>Wind data file</source>
        <translation>Soubor s daty větru</translation>
    </message>
    <message>
        <source>Formula of the wind</source>
        <translation>Vzorec větru</translation>
    </message>
    <message>
        <source>The wind w(x, y, t) = (u, v): steady, or changing with time (the tidal stream, the drifting vortex, the double gyre, a custom wind that uses t)</source>
        <translation>Vítr w(x, y, t) = (u, v): stálý, nebo měnící se s časem (slapový proud, unášený vír, dvojitý vír, vlastní vítr s proměnnou t)</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::Handout</name>
    <message>
        <source>Could not write %1: a handout is a PDF document, its name ends in .pdf.</source>
        <translation>Nelze zapsat %1: podklady pro výuku jsou dokument PDF a jeho název končí na .pdf.</translation>
    </message>
    <message>
        <source>Zermelo Navigator</source>
        <translation>Zermelo Navigator</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::MainWindow</name>
    <message>
        <source>%1 already exists. Replace it?</source>
        <translation>%1 už existuje. Nahradit?</translation>
    </message>
    <message>
        <source>Restore session</source>
        <translation>Obnovit relaci</translation>
    </message>
    <message>
        <source>Dismiss the message</source>
        <translation>Zavřít zprávu</translation>
    </message>
    <message>
        <source>x = %1 km, y = %2 km</source>
        <translation>x = %1 km, y = %2 km</translation>
    </message>
    <message>
        <source>computing in the background…</source>
        <translation>počítá se na pozadí…</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <source>&amp;Default scenario</source>
        <translation>Výchozí &amp;scénář</translation>
    </message>
    <message>
        <source>The linear shear of the paper with h = 1 km, V = 10 km/h</source>
        <translation>Lineární střih větru z článku s h = 1 km, V = 10 km/h</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Otevřít…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Otevřít &amp;nedávné</translation>
    </message>
    <message>
        <source>Open &amp;library</source>
        <translation>Otevřít z &amp;knihovny</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Uložit</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation>Uložit &amp;jako…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Ctrl+Shift+S</translation>
    </message>
    <message>
        <source>&amp;Export view…</source>
        <translation>&amp;Exportovat pohled…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Export optimal path as &amp;CSV…</source>
        <translation>Exportovat optimální trasu jako &amp;CSV…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <source>Export families and &amp;wavefronts as CSV…</source>
        <translation>Exportovat rodiny extremál a &amp;vlnoplochy jako CSV…</translation>
    </message>
    <message>
        <source>Co&amp;py view to clipboard</source>
        <translation>Zkopírovat &amp;pohled do schránky</translation>
    </message>
    <message>
        <source>Ctrl+Shift+C</source>
        <translation>Ctrl+Shift+C</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>Ukonči&amp;t</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>Úpr&amp;avy</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Zpět</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>Z&amp;novu</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Zobrazení</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>Př&amp;iblížit</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>&amp;Oddálit</translation>
    </message>
    <message>
        <source>&amp;Reset view</source>
        <translation>&amp;Výchozí pohled</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>&amp;Fit to paths</source>
        <translation>&amp;Zarámovat dráhy</translation>
    </message>
    <message>
        <source>Ctrl+F</source>
        <translation>Ctrl+F</translation>
    </message>
    <message>
        <source>Frame A, B and every curve shown</source>
        <translation>Zarámovat A, B a všechny zobrazené křivky</translation>
    </message>
    <message>
        <source>Show &amp;legend</source>
        <translation>Zobrazit &amp;legendu</translation>
    </message>
    <message>
        <source>&amp;Presentation mode</source>
        <translation>&amp;Prezentační režim</translation>
    </message>
    <message>
        <source>F5</source>
        <translation>F5</translation>
    </message>
    <message>
        <source>Large fonts and thick lines for a projector</source>
        <translation>Velké písmo a silné čáry pro projektor</translation>
    </message>
    <message>
        <source>E&amp;xperiments</source>
        <translation>E&amp;xperimenty</translation>
    </message>
    <message>
        <source>Experiment: %1</source>
        <translation>Experiment: %1</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Nápověda</translation>
    </message>
    <message>
        <source>&amp;About Zermelo Navigator</source>
        <translation>&amp;O programu Zermelo Navigator</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Jazyk</translation>
    </message>
    <message>
        <source>&amp;System default</source>
        <translation>Podle &amp;systému</translation>
    </message>
    <message>
        <source>Czech for a Czech or Slovak system locale, English otherwise</source>
        <translation>Čeština pro české nebo slovenské národní prostředí systému, jinak angličtina</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Scénář</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Výsledky</translation>
    </message>
    <message>
        <source>Heading and ground speed</source>
        <translation>Směr letu a rychlost vůči zemi</translation>
    </message>
    <message>
        <source>Custom wind</source>
        <translation>Vlastní vítr</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 — Zermelo Navigator</source>
        <translation>%1 — Zermelo Navigator</translation>
    </message>
    <message>
        <source>Default scenario</source>
        <translation>Výchozí scénář</translation>
    </message>
    <message>
        <source>Export view</source>
        <translation>Exportovat pohled</translation>
    </message>
    <message>
        <source>PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)</source>
        <translation>Obrázek PNG (*.png);;Dokument PDF (*.pdf);;Kresba SVG (*.svg)</translation>
    </message>
    <message>
        <source>Export size</source>
        <translation>Velikost exportu</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Šířka</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Výška</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportováno: %1</translation>
    </message>
    <message>
        <source>Export optimal path</source>
        <translation>Exportovat optimální trasu</translation>
    </message>
    <message>
        <source>CSV table (*.csv)</source>
        <translation>Tabulka CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export families and wavefronts</source>
        <translation>Exportovat rodiny extremál a vlnoplochy</translation>
    </message>
    <message>
        <source>The view was copied to the clipboard.</source>
        <translation>Pohled byl zkopírován do schránky.</translation>
    </message>
    <message>
        <source>&amp;Why several extremals? Conjugate points, caustic, cut locus</source>
        <translation>&amp;Proč více extremál? Konjugované body, kaustika, řezné místo</translation>
    </message>
    <message>
        <source>Conjugate points, the caustic and the cut locus</source>
        <translation>Konjugované body, kaustika a řezné místo</translation>
    </message>
    <message>
        <source>Show or hide the side &amp;panels</source>
        <translation>Zobrazit nebo skrýt boční &amp;panely</translation>
    </message>
    <message>
        <source>F9</source>
        <translation>F9</translation>
    </message>
    <message>
        <source>The whole window for the plane, and back</source>
        <translation>Celé okno pro rovinu, a zpět</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Kurz</translation>
    </message>
    <message>
        <source>Export &amp;handout…</source>
        <translation>Exportovat po&amp;dklady pro výuku…</translation>
    </message>
    <message>
        <source>Export handout</source>
        <translation>Exportovat podklady pro výuku</translation>
    </message>
    <message>
        <source>PDF document (*.pdf)</source>
        <translation>Dokument PDF (*.pdf)</translation>
    </message>
    <message>
        <source>One A4 page of PDF for the class: the figure, the scenario, the results and the heading plot</source>
        <translation>Jedna stránka A4 v PDF pro výuku: obrázek, scénář, výsledky a graf směru letu</translation>
    </message>
    <message>
        <source>The wind file changed on disk and was read again</source>
        <translation>Soubor s větrem se na disku změnil a byl načten znovu</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Take the wind from a data file: CSV, NetCDF or GRIB on a regular grid</source>
        <translation>Vzít vítr ze souboru s daty: CSV, NetCDF nebo GRIB na pravidelné mřížce</translation>
    </message>
    <message>
        <source>Open wind</source>
        <translation>Otevřít vítr</translation>
    </message>
    <message>
        <source>Wind files (*.csv *.nc *.nc4 *.grib *.grib2 *.grb *.grb2);;All files (*)</source>
        <translation>Soubory větru (*.csv *.nc *.nc4 *.grib *.grib2 *.grb *.grb2);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>The wind from %1</source>
        <translation>Vítr ze souboru %1</translation>
    </message>
    <message>
        <source>A and B were outside the data and were moved inside it</source>
        <translation>A a B ležely mimo data, proto byly přesunuty dovnitř</translation>
    </message>
    <message>
        <source>the departure was moved to the start of the data&apos;s time span</source>
        <translation>odlet byl posunut na začátek časového rozsahu dat</translation>
    </message>
    <message>
        <source>Open wi&amp;nd…</source>
        <translation>Otevřít vít&amp;r…</translation>
    </message>
    <message>
        <source>Opens a wind data file (CSV, NetCDF or GRIB, the format read from its content) as the scenario&apos;s wind; Ctrl+Z goes back to the wind before it</source>
        <translation>Otevře soubor s daty větru (CSV, NetCDF nebo GRIB, formát se pozná z obsahu) jako vítr scénáře; Ctrl+Z vrátí vítr předtím</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::PlaneView</name>
    <message>
        <source>Drag A (green) or B (red) to move them. Drag the background to pan, turn the wheel to zoom.
Keys: arrows pan, + and − zoom, Home resets the view.</source>
        <translation>Přetažením posunete A (zelený) nebo B (červený). Tažením pozadí posunete pohled, kolečkem myši jej zvětšíte.
Klávesy: šipky posun, + a − zvětšení, Home výchozí pohled.</translation>
    </message>
    <message>
        <source>x (km)</source>
        <translation>x (km)</translation>
    </message>
    <message>
        <source>y (km)</source>
        <translation>y (km)</translation>
    </message>
    <message>
        <source>Wind speed |w| (km/h)</source>
        <translation>Rychlost větru |w| (km/h)</translation>
    </message>
    <message>
        <source>|w| (km/h)</source>
        <translation>|w| (km/h)</translation>
    </message>
    <message>
        <source>Time-to-go map</source>
        <translation>Mapa zbývajícího času</translation>
    </message>
    <message>
        <source>|w| &gt; V: the wind is faster than the airship</source>
        <translation>|w| &gt; V: vítr je rychlejší než vzducholoď</translation>
    </message>
    <message>
        <source>Wind w</source>
        <translation>Vítr w</translation>
    </message>
    <message>
        <source>Isochrones of the time to go</source>
        <translation>Izochrony zbývajícího času</translation>
    </message>
    <message>
        <source>Extremals into B</source>
        <translation>Extremály do B</translation>
    </message>
    <message>
        <source>Extremals from A</source>
        <translation>Extremály z A</translation>
    </message>
    <message>
        <source>Wavefronts from A</source>
        <translation>Vlnoplochy z A</translation>
    </message>
    <message>
        <source>Pursuit (always point at B)</source>
        <translation>Stíhací křivka (míří stále na B)</translation>
    </message>
    <message>
        <source>Straight ground track</source>
        <translation>Přímá trať</translation>
    </message>
    <message>
        <source>Other extremals through A and B</source>
        <translation>Další extremály přes A a B</translation>
    </message>
    <message>
        <source>Optimal paths from the other starts</source>
        <translation>Optimální trasy z dalších startů</translation>
    </message>
    <message>
        <source>Previous path (updating)</source>
        <translation>Předchozí trasa (přepočítává se)</translation>
    </message>
    <message>
        <source>Optimal path, arrows = heading β</source>
        <translation>Optimální trasa, šipky = směr letu β</translation>
    </message>
    <message>
        <source>Start A, target B</source>
        <translation>Start A, cíl B</translation>
    </message>
    <message>
        <source>Airship</source>
        <translation>Vzducholoď</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>počítá se…</translation>
    </message>
    <message>
        <source>pursuit</source>
        <translation>stíhací křivka</translation>
    </message>
    <message>
        <source>straight track</source>
        <translation>přímá trať</translation>
    </message>
    <message>
        <source>The size %1 × %2 is out of range (%3 to %4 pixels).</source>
        <translation>Velikost %1 × %2 je mimo rozsah (%3 až %4 pixelů).</translation>
    </message>
    <message>
        <source>Zermelo Navigator</source>
        <translation>Zermelo Navigator</translation>
    </message>
    <message>
        <source>Zermelo navigation: plane view</source>
        <translation>Zermelova navigace: pohled na rovinu</translation>
    </message>
    <message>
        <source>Exported by Zermelo Navigator</source>
        <translation>Exportováno programem Zermelo Navigator</translation>
    </message>
    <message>
        <source>Unknown export format &quot;%1&quot;: use .png, .pdf or .svg.</source>
        <translation>Neznámý formát exportu „%1“: použijte .png, .pdf nebo .svg.</translation>
    </message>
    <message>
        <source>Time to go (h)</source>
        <translation>Zbývající čas (h)</translation>
    </message>
    <message>
        <source>Caustic: where the extremals from A focus</source>
        <translation>Kaustika: kde se extremály z A soustředí</translation>
    </message>
    <message>
        <source>Cut locus: two optimal paths from A meet</source>
        <translation>Řezné místo: potkávají se dvě optimální cesty z A</translation>
    </message>
    <message>
        <source>Near-optimal corridor: extra time of a path through each point</source>
        <translation>Koridor téměř optimálních cest: časová ztráta cesty přes každý bod</translation>
    </message>
    <message>
        <source>Conjugate point: the extremal stops being optimal</source>
        <translation>Konjugovaný bod: extremála přestává být optimální</translation>
    </message>
    <message>
        <source>the PDF could not be written (is the disk full?)</source>
        <translation>PDF nelze zapsat (není disk plný?)</translation>
    </message>
    <message>
        <source>Could not write %1: the folder %2 does not exist.</source>
        <translation>Nelze zapsat %1: složka %2 neexistuje.</translation>
    </message>
    <message>
        <source>Could not write %1: %2.</source>
        <translation>Nelze zapsat %1: %2.</translation>
    </message>
    <message>
        <source>the image could not be encoded</source>
        <translation>obrázek nelze zakódovat</translation>
    </message>
    <message>
        <source>the disk is full</source>
        <translation>disk je plný</translation>
    </message>
    <message>
        <source>×: a start from which B cannot be reached</source>
        <translation>×: start, ze kterého nelze B dosáhnout</translation>
    </message>
    <message>
        <source>Grey: B cannot be reached from there</source>
        <translation>Šedě: odtud nelze B dosáhnout</translation>
    </message>
    <message>
        <source>Optimal path</source>
        <translation>Optimální trasa</translation>
    </message>
    <message>
        <source>Other starts&apos; optima</source>
        <translation>Optima z dalších startů</translation>
    </message>
    <message>
        <source>Other extremals</source>
        <translation>Další extremály</translation>
    </message>
    <message>
        <source>Previous path</source>
        <translation>Předchozí trasa</translation>
    </message>
    <message>
        <source>Pursuit</source>
        <translation>Stíhací křivka</translation>
    </message>
    <message>
        <source>Straight track</source>
        <translation>Přímá trať</translation>
    </message>
    <message>
        <source>Conjugate points</source>
        <translation>Konjugované body</translation>
    </message>
    <message>
        <source>Caustic</source>
        <translation>Kaustika</translation>
    </message>
    <message>
        <source>Cut locus</source>
        <translation>Řezné místo</translation>
    </message>
    <message>
        <source>Near-optimal corridor</source>
        <translation>Téměř optimální koridor</translation>
    </message>
    <message>
        <source>Wavefronts</source>
        <translation>Vlnoplochy</translation>
    </message>
    <message>
        <source>Isochrones</source>
        <translation>Izochrony</translation>
    </message>
    <message>
        <source>|w| &gt; V</source>
        <translation>|w| &gt; V</translation>
    </message>
    <message>
        <source>× cannot reach B</source>
        <translation>× nedosáhne B</translation>
    </message>
    <message>
        <source>Grey: B unreachable</source>
        <translation>Šedě: B nedosažitelný</translation>
    </message>
    <message>
        <source>No caustic: %1</source>
        <translation>Bez kaustiky: %1</translation>
    </message>
    <message>
        <source>No caustic in view: the extremals from A do not focus here</source>
        <translation>Kaustika v záběru není: extremály z A se zde nesbíhají</translation>
    </message>
    <message>
        <source>No caustic in view</source>
        <translation>Kaustika v záběru není</translation>
    </message>
    <message>
        <source>No cut locus: %1</source>
        <translation>Bez řezného místa: %1</translation>
    </message>
    <message>
        <source>No cut locus in view: one optimal path from A reaches each point</source>
        <translation>Řezné místo v záběru není: do každého bodu vede z A jedna optimální trasa</translation>
    </message>
    <message>
        <source>No cut locus in view</source>
        <translation>Řezné místo v záběru není</translation>
    </message>
    <message>
        <source>No other extremal through A and B</source>
        <translation>Žádná další extremála přes A a B</translation>
    </message>
    <message>
        <source>No other extremal</source>
        <translation>Žádná další extremála</translation>
    </message>
    <message>
        <source>|w| &gt; V nowhere in view</source>
        <translation>|w| &gt; V nikde v záběru</translation>
    </message>
    <message>
        <source>No |w| &gt; V in view</source>
        <translation>|w| &gt; V v záběru není</translation>
    </message>
    <message>
        <source>Wind w at %1 h</source>
        <translation>Vítr w v čase %1 h</translation>
    </message>
    <message>
        <source>Wind at %1 h</source>
        <translation>Vítr v %1 h</translation>
    </message>
    <message>
        <source>Corridor: steady winds only</source>
        <translation>Koridor: jen pro stálý vítr</translation>
    </message>
    <message>
        <source>Wind data (extent)</source>
        <translation>Data větru (rozsah)</translation>
    </message>
    <message>
        <source>Wind data</source>
        <translation>Data větru</translation>
    </message>
    <message>
        <source>Extremals from A (leaving at %1)</source>
        <translation>Extremály z A (odlet v %1)</translation>
    </message>
    <message>
        <source>Extremals from A (%1)</source>
        <translation>Extremály z A (%1)</translation>
    </message>
    <message>
        <source>Wavefronts from A (leaving at %1)</source>
        <translation>Vlnoplochy z A (odlet v %1)</translation>
    </message>
    <message>
        <source>Wavefronts (%1)</source>
        <translation>Vlnoplochy (%1)</translation>
    </message>
    <message>
        <source>Pursuit (always point at B), leaving at %1</source>
        <translation>Stíhací křivka (míří stále na B), odlet v %1</translation>
    </message>
    <message>
        <source>Pursuit (%1)</source>
        <translation>Stíhací křivka (%1)</translation>
    </message>
    <message>
        <source>Straight ground track, leaving at %1</source>
        <translation>Přímá trať, odlet v %1</translation>
    </message>
    <message>
        <source>Straight track (%1)</source>
        <translation>Přímá trať (%1)</translation>
    </message>
    <message>
        <source>Caustic: where the extremals from A leaving at %1 focus</source>
        <translation>Kaustika: kde se soustředí extremály z A s odletem v %1</translation>
    </message>
    <message>
        <source>Caustic (%1)</source>
        <translation>Kaustika (%1)</translation>
    </message>
    <message>
        <source>Cut locus: two optimal paths from A leaving at %1 meet</source>
        <translation>Řezné místo: potkávají se dvě optimální cesty z A s odletem v %1</translation>
    </message>
    <message>
        <source>Cut locus (%1)</source>
        <translation>Řezné místo (%1)</translation>
    </message>
    <message>
        <source>Extremals into B (arriving at %1)</source>
        <translation>Extremály do B (přílet v %1)</translation>
    </message>
    <message>
        <source>Extremals into B (%1)</source>
        <translation>Extremály do B (%1)</translation>
    </message>
    <message>
        <source>Isochrones of the time from A (leaving at %1)</source>
        <translation>Izochrony času od A (odlet v %1)</translation>
    </message>
    <message>
        <source>Isochrones from A (%1)</source>
        <translation>Izochrony od A (%1)</translation>
    </message>
    <message>
        <source>Time from A (leaving at %1)</source>
        <translation>Čas od A (odlet v %1)</translation>
    </message>
    <message>
        <source>Time from A (h), leaving at %1</source>
        <translation>Čas od A (h), odlet v %1</translation>
    </message>
    <message>
        <source>Near-optimal corridor: not drawn for a wind that changes with time (the time to go to B depends on when the airship is there)</source>
        <translation>Téměř optimální koridor: pro vítr měnící se s časem se nekreslí (zbývající čas do B závisí na tom, kdy tam vzducholoď je)</translation>
    </message>
    <message>
        <source>Extremals into B: not drawn without an optimal path, whose arrival they share</source>
        <translation>Extremály do B: bez optimální cesty, s jejímž příletem přilétají, se nekreslí</translation>
    </message>
    <message>
        <source>Extremals into B: no arrival time</source>
        <translation>Extremály do B: chybí čas příletu</translation>
    </message>
    <message>
        <source>No-fly zones: drag one to move it, its white handles to resize or reshape it; right-click for its menu.</source>
        <translation>Bezletové zóny: tažením zónu posunete, tažením jejích bílých úchytů změníte její velikost nebo tvar; pravé tlačítko otevře její nabídku.</translation>
    </message>
    <message>
        <source>Plane</source>
        <translation>Rovina</translation>
    </message>
    <message>
        <source>No-fly zones</source>
        <translation>Bezletové zóny</translation>
    </message>
    <message>
        <source>Move no-fly zone</source>
        <translation>Posunout bezletovou zónu</translation>
    </message>
    <message>
        <source>A no-fly zone&apos;s radius must be more than zero: kept at %1 km</source>
        <translation>Poloměr bezletové zóny musí být větší než nula: ponechán na %1 km</translation>
    </message>
    <message>
        <source>Resize no-fly zone</source>
        <translation>Změnit velikost bezletové zóny</translation>
    </message>
    <message>
        <source>Move a corner of a no-fly zone</source>
        <translation>Posunout vrchol bezletové zóny</translation>
    </message>
    <message>
        <source>Not changed: %1</source>
        <translation>Nezměněno: %1</translation>
    </message>
    <message>
        <source>Add &amp;circular no-fly zone</source>
        <translation>Přidat &amp;kruhovou bezletovou zónu</translation>
    </message>
    <message>
        <source>Adds a circular no-fly zone in the middle of the view, or the free spot nearest to it; drag its rim to resize it</source>
        <translation>Přidá kruhovou bezletovou zónu doprostřed pohledu nebo na nejbližší volné místo; tažením jejího okraje změníte její velikost</translation>
    </message>
    <message>
        <source>Add &amp;polygon no-fly zone</source>
        <translation>Přidat &amp;mnohoúhelníkovou bezletovou zónu</translation>
    </message>
    <message>
        <source>Draws a polygon no-fly zone: click its corners, double-click or press Enter to finish, Esc to cancel</source>
        <translation>Nakreslí mnohoúhelníkovou bezletovou zónu: klikejte na její vrcholy, dvojklik nebo Enter ji dokončí, Esc kreslení zruší</translation>
    </message>
    <message>
        <source>&amp;Delete no-fly zone</source>
        <translation>&amp;Smazat bezletovou zónu</translation>
    </message>
    <message>
        <source>Deletes the selected no-fly zone (click a zone to select it)</source>
        <translation>Smaže vybranou bezletovou zónu (zónu vyberete kliknutím)</translation>
    </message>
    <message>
        <source>Clea&amp;r no-fly zones</source>
        <translation>Smazat &amp;všechny bezletové zóny</translation>
    </message>
    <message>
        <source>Deletes every no-fly zone</source>
        <translation>Smaže všechny bezletové zóny</translation>
    </message>
    <message>
        <source>Add circular no-fly zone</source>
        <translation>Přidat kruhovou bezletovou zónu</translation>
    </message>
    <message>
        <source>No zone added: %1</source>
        <translation>Zóna nepřidána: %1</translation>
    </message>
    <message>
        <source>Click the corners of the no-fly zone; double-click or press Enter to finish, Esc to cancel</source>
        <translation>Klikejte na vrcholy bezletové zóny; dvojklik nebo Enter ji dokončí, Esc kreslení zruší</translation>
    </message>
    <message>
        <source>Add polygon no-fly zone</source>
        <translation>Přidat mnohoúhelníkovou bezletovou zónu</translation>
    </message>
    <message>
        <source>Delete no-fly zone</source>
        <translation>Smazat bezletovou zónu</translation>
    </message>
    <message>
        <source>Clear no-fly zones</source>
        <translation>Smazat všechny bezletové zóny</translation>
    </message>
    <message>
        <source>Drawing a polygon no-fly zone, corners so far: %1. Click to add a corner, double-click or press Enter to finish, Backspace to take the last corner back, Esc to cancel.</source>
        <translation>Kreslí se mnohoúhelníková bezletová zóna, zatím vrcholů: %1. Kliknutím přidáte vrchol, dvojklik nebo Enter ji dokončí, Backspace vezme poslední vrchol zpět, Esc kreslení zruší.</translation>
    </message>
    <message>
        <source>%1 selected. Drag inside it to move it, drag the white handle on its rim to resize it; Delete deletes it.</source>
        <translation>Vybrána: %1. Tažením uvnitř ji posunete, tažením bílého úchytu na okraji změníte její velikost; Delete ji smaže.</translation>
    </message>
    <message>
        <source>%1 selected. Drag inside it to move it, drag the white handle at a corner to move that corner; Delete deletes it.</source>
        <translation>Vybrána: %1. Tažením uvnitř ji posunete, tažením bílého úchytu ve vrcholu posunete ten vrchol; Delete ji smaže.</translation>
    </message>
    <message>
        <source>The plane: the wind, the start A, the target B and the paths; no-fly zones: %1.</source>
        <translation>Rovina: vítr, start A, cíl B a dráhy; bezletových zón: %1.</translation>
    </message>
    <message>
        <source>Radius %1 km; release to add the no-fly zone, Esc to cancel</source>
        <translation>Poloměr %1 km; uvolněním tlačítka zónu přidáte, Esc kreslení zruší</translation>
    </message>
    <message>
        <source>Dra&amp;w circular no-fly zone</source>
        <translation>Nakreslit kruhovou bezletovou zónu &amp;tažením</translation>
    </message>
    <message>
        <source>Draws a circular no-fly zone: press at its centre and drag to its radius, release to add it, Esc to cancel</source>
        <translation>Nakreslí kruhovou bezletovou zónu: stiskněte tlačítko v jejím středu a táhněte na její poloměr, uvolněním ji přidáte, Esc kreslení zruší</translation>
    </message>
    <message>
        <source>Press at the centre of the no-fly zone and drag to its radius; Esc to cancel</source>
        <translation>Stiskněte tlačítko ve středu bezletové zóny a táhněte na její poloměr; Esc kreslení zruší</translation>
    </message>
    <message>
        <source>No zone added: drag from the centre outwards to give the zone its radius</source>
        <translation>Zóna nepřidána: táhněte od středu ven, tím zóně dáte poloměr</translation>
    </message>
    <message>
        <source>Draw circular no-fly zone</source>
        <translation>Nakreslit kruhovou bezletovou zónu</translation>
    </message>
    <message>
        <source>Drawing a circular no-fly zone: centre (%1, %2) km, radius %3 km. Release to add it, Esc to cancel.</source>
        <translation>Kreslí se kruhová bezletová zóna: střed (%1, %2) km, poloměr %3 km. Uvolněním tlačítka ji přidáte, Esc kreslení zruší.</translation>
    </message>
    <message>
        <source>Drawing a circular no-fly zone: press at its centre and drag to its radius, Esc to cancel.</source>
        <translation>Kreslí se kruhová bezletová zóna: stiskněte tlačítko v jejím středu a táhněte na její poloměr, Esc kreslení zruší.</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::ResultsPanel</name>
    <message>
        <source>&amp;Copy the results</source>
        <translation>&amp;Kopírovat výsledky</translation>
    </message>
    <message>
        <source>Copy the results as text to the clipboard</source>
        <translation>Zkopírovat výsledky jako text do schránky</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::ScenarioFileController</name>
    <message>
        <source>Open %1</source>
        <translation>Otevřít %1</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Otevřeno: %1</translation>
    </message>
    <message>
        <source>Opened %1: %2</source>
        <translation>Otevřeno %1: %2</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Uloženo: %1</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>No recent files</source>
        <translation>Žádné nedávné soubory</translation>
    </message>
    <message>
        <source>&amp;Clear the list</source>
        <translation>&amp;Vymazat seznam</translation>
    </message>
    <message>
        <source>Open scenario</source>
        <translation>Otevřít scénář</translation>
    </message>
    <message>
        <source>Zermelo scenario (*.json);;All files (*)</source>
        <translation>Scénář Zermelo (*.json);;Všechny soubory (*)</translation>
    </message>
    <message>
        <source>Save scenario</source>
        <translation>Uložit scénář</translation>
    </message>
    <message>
        <source>Zermelo scenario (*.json)</source>
        <translation>Scénář Zermelo (*.json)</translation>
    </message>
    <message>
        <source>%1 was changed on disk since it was opened or saved, so it was not overwritten: save under another name (Save as…) or open it again.</source>
        <translation>%1 se na disku změnil od otevření nebo uložení, proto nebyl přepsán: uložte jej pod jiným jménem (Uložit jako…) nebo jej otevřete znovu.</translation>
    </message>
    <message>
        <source>Saved %1 (it had been deleted from the disk and was written anew)</source>
        <translation>Uloženo: %1 (soubor byl z disku smazán a byl zapsán znovu)</translation>
    </message>
</context>
<context>
    <name>zermelo::ui::TimePlot</name>
    <message>
        <source>The heading β of the optimal path (left axis) and the ground speed (right axis) against the time since A.</source>
        <translation>Směr letu β na optimální trase (levá osa) a rychlost vůči zemi (pravá osa) v závislosti na čase od startu z A.</translation>
    </message>
    <message>
        <source>t (h)</source>
        <translation>t (h)</translation>
    </message>
    <message>
        <source>β (°)</source>
        <translation>β (°)</translation>
    </message>
    <message>
        <source>ground speed (km/h)</source>
        <translation>rychlost vůči zemi (km/h)</translation>
    </message>
    <message>
        <source>heading β</source>
        <translation>směr letu β</translation>
    </message>
    <message>
        <source>ground speed</source>
        <translation>rychlost vůči zemi</translation>
    </message>
    <message>
        <source>No optimal path</source>
        <translation>Žádná optimální trasa</translation>
    </message>
    <message>
        <source>Solving…</source>
        <translation>Řeší se…</translation>
    </message>
</context>
</TS>
