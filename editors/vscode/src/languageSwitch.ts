// Which language a document should be switched to. Pure: no `vscode` import.
import { detectDotYLanguage, hasDotYExtension } from './detect';

export const YAGI = 'yagi';
/** Language ids other extensions use for Yacc/Bison, in order of preference. */
export const BISON_IDS = ['yacc', 'bison'];

/**
 * The language a freshly opened document should get, or undefined to leave it alone.
 * Only `.y` files opened as plain text or as Yacc/Bison (by another extension) are
 * considered, and they become YAGI only when their content is YAGI and has no Yacc/Bison
 * marker. A document the user switched by hand is never passed here (see extension.ts).
 */
export function autoLanguageFor(fileName: string, languageId: string, text: string): string | undefined {
  if (!hasDotYExtension(fileName)) return undefined;
  if (languageId !== 'plaintext' && !BISON_IDS.includes(languageId)) return undefined;
  return detectDotYLanguage(text) === 'yagi' ? YAGI : undefined;
}

/** Target of the "switch language" command: YAGI ⇄ Yacc/Bison (if installed) or plain text. */
export function toggledLanguage(languageId: string, available: readonly string[]): string {
  if (languageId !== YAGI) return YAGI;
  return BISON_IDS.find((id) => available.includes(id)) ?? 'plaintext';
}
