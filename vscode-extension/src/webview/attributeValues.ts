/** Pure rules for the control values: defaults, carrying values across edits, randomizing. */
import type { AttributeInfo } from '../protocol';

/** A number for int/float, a boolean for bool, the name of one of its values for an enum. */
export type AttributeValue = number | boolean | string;
export type AttributeValues = { [name: string]: AttributeValue };

export function hasRange(attribute: AttributeInfo): attribute is AttributeInfo & { min: number; max: number } {
  return typeof attribute.min === 'number' && typeof attribute.max === 'number';
}

/** An enum's values; empty for the other types. */
export function enumValues(attribute: AttributeInfo): string[] {
  return attribute.type === 'enum' && Array.isArray(attribute.values) ? attribute.values : [];
}

export function defaultValue(attribute: AttributeInfo): AttributeValue {
  if (attribute.type === 'enum') {
    const values = enumValues(attribute);
    return typeof attribute.default === 'string' && values.includes(attribute.default) ? attribute.default : values[0] ?? '';
  }
  if (attribute.type === 'bool') return typeof attribute.default === 'boolean' ? attribute.default : false;
  const value = typeof attribute.default === 'number' ? attribute.default : hasRange(attribute) ? attribute.min : 0;
  return attribute.type === 'int' ? Math.round(value) : value;
}

/** Whether `value` is one the generator accepts for `attribute` (right type, inside the range). */
export function isValidValue(attribute: AttributeInfo, value: AttributeValue | undefined): boolean {
  if (attribute.type === 'enum') return typeof value === 'string' && enumValues(attribute).includes(value);
  if (attribute.type === 'bool') return typeof value === 'boolean';
  if (typeof value !== 'number' || !Number.isFinite(value)) return false;
  if (attribute.type === 'int' && !Number.isInteger(value)) return false;
  return !hasRange(attribute) || (value >= attribute.min && value <= attribute.max);
}

/**
 * The values for a new attribute list: a value the user set survives an edit of the file as long
 * as it still fits the attribute; anything else starts at its default.
 */
export function reconcileValues(attributes: AttributeInfo[], previous: AttributeValues): AttributeValues {
  const values: AttributeValues = {};
  for (const attribute of attributes) {
    const old = previous[attribute.name];
    values[attribute.name] = isValidValue(attribute, old) ? (old as AttributeValue) : defaultValue(attribute);
  }
  return values;
}

/** Slider step: whole numbers for ints, about 1/100 of the range for floats. */
export function stepFor(attribute: AttributeInfo): number {
  if (attribute.type === 'int') return 1;
  if (!hasRange(attribute) || attribute.max <= attribute.min) return 0.01;
  const span = attribute.max - attribute.min;
  return Math.pow(10, Math.floor(Math.log10(span / 100)));
}

/**
 * "Randomize" (thesis 5.1.1): every attribute drawn uniformly in its range. An unbounded number
 * keeps its value, because there is no range to draw from.
 */
export function randomValues(
  attributes: AttributeInfo[],
  current: AttributeValues,
  random: () => number = Math.random,
): AttributeValues {
  const values: AttributeValues = { ...current };
  for (const attribute of attributes) {
    if (attribute.type === 'enum') {
      const choices = enumValues(attribute);
      if (choices.length > 0) values[attribute.name] = choices[Math.min(choices.length - 1, Math.floor(random() * choices.length))];
    } else if (attribute.type === 'bool') {
      values[attribute.name] = random() < 0.5;
    } else if (hasRange(attribute)) {
      const { min, max } = attribute;
      if (attribute.type === 'int') {
        values[attribute.name] = Math.min(max, Math.floor(min + random() * (max - min + 1)));
      } else {
        const step = stepFor(attribute);
        const drawn = min + random() * (max - min);
        // Rounded to the slider's step so that the slider shows the value exactly.
        values[attribute.name] = Math.min(max, Math.max(min, roundTo(drawn, step)));
      }
    }
  }
  return values;
}

export function roundTo(value: number, step: number): number {
  const decimals = Math.max(0, -Math.floor(Math.log10(step)));
  return Number((Math.round(value / step) * step).toFixed(decimals));
}

export function randomSeed(random: () => number = Math.random): number {
  return Math.floor(random() * 0x100000000) >>> 0;
}

/** Groups in order of first appearance. */
export function groupAttributes(attributes: AttributeInfo[]): Map<string, AttributeInfo[]> {
  const groups = new Map<string, AttributeInfo[]>();
  for (const attribute of attributes) {
    const group = attribute.group || (attribute.origin === 'shapeKey' ? 'Shape keys' : 'Attributes');
    let members = groups.get(group);
    if (members === undefined) groups.set(group, (members = []));
    members.push(attribute);
  }
  return groups;
}
